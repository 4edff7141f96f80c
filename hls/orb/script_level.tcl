# Vitis HLS flow for orb_level_accel: C-simulation against the golden model, synthesis, and IP export.
#
# NOT RUN in this repository: the vendor tools are not installed here (and not needed for the normal build, which
# compiles orb_level_accel.cc natively as C-simulation and tests it against the golden model; see
# hls/orb/CMakeLists.txt and tests/unit/hls_orb.cmake). A user with Vitis HLS runs, from the repository root:
#
#     vitis_hls -f hls/orb/script_level.tcl                   # 2048-pixel line buffers and tables
#     vitis_hls -f hls/orb/script_level.tcl -tclargs 1280     # a 1280-wide build
#
# The testbench links the golden model (sw/orb, sw/fast) and OpenCV; point OPENCV_PREFIX at an OpenCV install if it is
# not under /usr. The generated rotated-test ROM header (only the patch kernel needs it, but the testbench's whole-frame
# case runs both) comes from the CMake build: `cmake --build <dir> --target covis_orb_brief_rom`, then point
# COVIS_GENERATED at <dir>/generated. The exported IP's register offsets are Vitis's own (pointer arguments take two
# words); drivers/orb reads offsets from hw/ip/orb/data/orb_level.regs.json, which describes the RTL IP.

set max_width 2048
if {[llength $argv] > 0} { set max_width [lindex $argv 0] }
if {[info exists ::env(OPENCV_PREFIX)]} { set opencv $::env(OPENCV_PREFIX) } else { set opencv /usr }
if {[info exists ::env(COVIS_GENERATED)]} { set generated $::env(COVIS_GENERATED) } else { set generated build/generated }

set root [file normalize [file join [file dirname [info script]] .. ..]]
set cflags "-std=c++14 -I$root -DCOVIS_USE_VENDOR_HLS_HEADERS -DCOVIS_ORB_MAX_WIDTH=$max_width"
set tbflags "-std=c++20 -I$root -I$generated/hls/orb -DCOVIS_USE_VENDOR_HLS_HEADERS -DCOVIS_ORB_MAX_WIDTH=$max_width -I$opencv/include/opencv4"

open_project -reset orb_level_accel_w$max_width
set_top orb_level_accel
add_files $root/hls/orb/orb_level_accel.cc -cflags $cflags
add_files -tb $root/hls/orb/orb_accel_tb.cc -cflags $tbflags
add_files -tb $root/hls/orb/orb_csim.cc -cflags $tbflags
add_files -tb $root/hls/orb/orb_patch_accel.cc -cflags $tbflags
foreach f {orb_options linear_exact_resize orb_pyramid gaussian_blur7 harris_score retain_best orientation
           rbrief_pattern steered_brief orb_golden orb_records orb_frame_plan orb_select} {
  add_files -tb $root/sw/orb/$f.cc -cflags $tbflags
}
foreach f {sw/fast/fast9.cc sw/fast/fast9_simd.cc sw/core/image_io.cc} { add_files -tb $root/$f -cflags $tbflags }

open_solution -reset solution1 -flow_target vivado
set_part xc7z020clg400-1
create_clock -period 150MHz -name default

csim_design -ldflags "-L$opencv/lib -lopencv_core -lopencv_imgproc"
csynth_design
export_design -format ip_catalog -vendor covis -library hls -ipname orb_level_accel -version 1.0 \
  -description "ORB level pass: FAST-9 + NMS corners, 7x7 blur, INTER_LINEAR_EXACT resize; bit-exact with covis golden"
exit
