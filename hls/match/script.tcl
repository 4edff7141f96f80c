# Vitis HLS flow for the matcher kernel (match_accel): C-simulation, synthesis at 150 MHz, IP export.
#
# NOT RUN in this repository: the vendor tools are not installed here (and not needed for the normal build, which
# compiles match_accel.cc natively as C-simulation and tests it against the golden model; see hls/match/CMakeLists.txt,
# tests/unit/hls_match.cmake and tests/cosim/match.cmake). A user with Vitis HLS runs, from the repository root:
#
#     vitis_hls -f hls/match/script.tcl                  # LANES 32, TRAIN_WORDS 4096 (the RTL defaults)
#     vitis_hls -f hls/match/script.tcl -tclargs 16 8192 # other lane count / train memory
#
# The C-simulation testbench is the unit test's kernel-level check reduced to plain C++ (match_accel_tb.cc is not
# written yet: csim_design is therefore left out below; run the native suite `hls_match_test` instead). The exported
# IP's ports follow the project convention (ap_clk, ap_rst_n, s_axi_control_*, interrupt, src_T*, knn_T*), and its
# register offsets are those of hw/ip/match/data/match.regs.json for the arguments (n_train ... cycles); the ID,
# VERSION, LANES and TRAIN_WORDS registers exist only in the RTL, so a driver for the HLS export must skip that check.

set lanes 32
set train_words 4096
if {[llength $argv] > 0} { set lanes [lindex $argv 0] }
if {[llength $argv] > 1} { set train_words [lindex $argv 1] }

set root [file normalize [file join [file dirname [info script]] .. ..]]
set cflags "-std=c++14 -I$root -DCOVIS_USE_VENDOR_HLS_HEADERS -DMATCH_LANES=$lanes -DMATCH_TRAIN_WORDS=$train_words"

open_project -reset match_accel_l${lanes}_w${train_words}
set_top match_accel
add_files $root/hls/match/match_accel.cc -cflags $cflags
open_solution -reset -flow_target vivado solution1
set_part xc7z020clg400-1
create_clock -period 6.667 -name default
config_interface -m_axi_addr64=false
csynth_design
export_design -format ip_catalog -rtl verilog -vendor covis -library hls -version 1.0
exit
