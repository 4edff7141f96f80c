# Vitis HLS flow for the matcher kernel (match_accel): C-simulation, synthesis at 150 MHz, IP export.
#
# NOT RUN in this repository: the vendor tools are not installed here (and not needed for the normal build, which
# compiles match_accel.cc natively as C-simulation and tests it against the golden model; see hls/match/CMakeLists.txt,
# tests/unit/hls_match.cmake and tests/cosim/match.cmake). A user with Vitis HLS runs, from the repository root:
#
#     vitis_hls -f hls/match/script.tcl                     # LANES 26, L2_LANES 12, TRAIN_WORDS 4096 (RTL defaults)
#     vitis_hls -f hls/match/script.tcl -tclargs 16 8 8192  # other lane counts / train memory
#
# csim_design runs hls/match/match_accel_tb.cc (self-contained: generated descriptors and a brute-force reference;
# the same file is the native ctest match_accel_tb, and hls_match_test covers real descriptors). The exported
# IP's ports follow the project convention (ap_clk, ap_rst_n, s_axi_control_*, interrupt, src_T*, knn_T*), and its
# register offsets are those of hw/ip/match/data/match.regs.json for the arguments (n_train ... cycles); the ID,
# VERSION, LANES, TRAIN_WORDS and L2_LANES registers exist only in the RTL, so a driver for the HLS export must skip that check.
#
# The kernel includes regs/match_consts.h, generated from hw/ip/match/data/match.regs.json by the CMake configure step:
# COVIS_GENERATED names the build's generated dir (default build/generated).

set lanes 26
set l2_lanes 12
set train_words 4096
if {[llength $argv] > 0} { set lanes [lindex $argv 0] }
if {[llength $argv] > 1} { set l2_lanes [lindex $argv 1] }
if {[llength $argv] > 2} { set train_words [lindex $argv 2] }

set root [file normalize [file join [file dirname [info script]] .. ..]]
if {[info exists ::env(COVIS_GENERATED)]} { set generated $::env(COVIS_GENERATED) } else { set generated build/generated }
set cflags "-std=c++14 -I$root -I$generated -DCOVIS_USE_VENDOR_HLS_HEADERS -DMATCH_LANES=$lanes -DMATCH_L2_LANES=$l2_lanes -DMATCH_TRAIN_WORDS=$train_words"

open_project -reset match_accel_l${lanes}_${l2_lanes}_w${train_words}
set_top match_accel
add_files $root/hls/match/match_accel.cc -cflags $cflags
add_files -tb $root/hls/match/match_accel_tb.cc -cflags $cflags
open_solution -reset -flow_target vivado solution1
set_part xc7z020clg400-1
create_clock -period 6.667 -name default
csim_design
config_interface -m_axi_addr64=false
csynth_design
export_design -format ip_catalog -rtl verilog -vendor covis -library hls -version 1.0
exit
