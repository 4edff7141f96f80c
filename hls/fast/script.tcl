# Vitis HLS flow for the FAST kernel: C-simulation against cv::FAST, synthesis, and IP export.
#
# NOT RUN in this repository: the vendor tools are not installed here (and not needed for the normal build, which
# compiles fast_accel.cc natively as C-simulation and tests it against the golden model; see hls/fast/CMakeLists.txt
# and tests/unit/fast.cmake). A user with Vitis HLS runs, from the repository root:
#
#     vitis_hls -f hls/fast/script.tcl                     # 2048-pixel line buffers
#     vitis_hls -f hls/fast/script.tcl -tclargs 1024       # the 1024-wide build
#
# The testbench compares with cv::FAST and needs OpenCV (core, imgproc, features2d); point OPENCV_PREFIX at an
# OpenCV install if it is not under /usr. The exported IP's ports follow the project convention (ap_clk, ap_rst_n,
# s_axi_control_*, interrupt, src_T*, corners_T*), so drivers/ and sim/ work with it as with hw/ip/fast. The kernel
# includes regs/fast_consts.h, generated from hw/ip/fast/data/fast.regs.json by the CMake configure step:
# COVIS_GENERATED names the build's generated dir (default build/generated).

set max_width 2048
if {[llength $argv] > 0} { set max_width [lindex $argv 0] }
if {[info exists ::env(OPENCV_PREFIX)]} { set opencv $::env(OPENCV_PREFIX) } else { set opencv /usr }
if {[info exists ::env(COVIS_GENERATED)]} { set generated $::env(COVIS_GENERATED) } else { set generated build/generated }

set root [file normalize [file join [file dirname [info script]] .. ..]]
set cflags "-std=c++14 -I$root -I$generated -DCOVIS_USE_VENDOR_HLS_HEADERS -DCOVIS_FAST_MAX_WIDTH=$max_width"
set tbflags "-std=c++17 -I$root -I$generated -DCOVIS_USE_VENDOR_HLS_HEADERS -DCOVIS_FAST_MAX_WIDTH=$max_width -I$opencv/include/opencv4"

open_project -reset fast_accel_w$max_width
set_top fast_accel
add_files $root/hls/fast/fast_accel.cc -cflags $cflags
add_files -tb $root/hls/fast/fast_accel_tb.cc -cflags $tbflags

open_solution -reset solution1 -flow_target vivado
set_part xc7z020clg400-1
create_clock -period 150MHz -name default

csim_design -ldflags "-L$opencv/lib -lopencv_core -lopencv_imgproc -lopencv_features2d"
csynth_design
export_design -format ip_catalog -vendor covis -library hls -ipname fast_accel -version 1.0 \
  -description "FAST-9/16 corners with 3x3 NMS, bit-exact with cv::FAST"
exit
