# Vitis HLS flow for orb_level_accel: C-simulation against the golden model, synthesis, and IP export.
#
# NOT RUN in this repository: the vendor tools are not installed here (and not needed for the normal build, which
# compiles orb_level_accel.cc natively as C-simulation and tests it against the golden model; see
# hls/orb/CMakeLists.txt and tests/unit/hls_orb.cmake). A user with Vitis HLS runs, from the repository root:
#
#     vitis_hls -f hls/orb/script_level.tcl                   # 2048-pixel line buffers and tables
#     vitis_hls -f hls/orb/script_level.tcl -tclargs 1280     # a 1280-wide build
#
# The testbench (tests/unit/hls_orb/orb_accel_tb.cc) links the golden model (sw/orb, sw/fast), the kernels' host
# wrappers (sim/orb, sw/cosim) and OpenCV; point OPENCV_PREFIX at an OpenCV install if it is not under /usr. The
# generated headers come from the CMake build: the register headers are written when it is configured, the
# rotated-test ROM header by `cmake --build <dir> --target covis_orb_brief_rom` (only the patch kernel needs it, but
# the testbench's whole-frame case runs both); then point COVIS_GENERATED at <dir>/generated. The exported IP's
# register offsets are Vitis's own (pointer arguments take two words); drivers/orb reads offsets from
# hw/ip/orb/data/orb_level.regs.json, which describes the RTL IP.

set max_width 2048
if {[llength $argv] > 0} { set max_width [lindex $argv 0] }
source [file join [file dirname [info script]] orb_hls_project.tcl]
orb_hls_project orb_level_accel orb_level_accel_w$max_width $max_width
export_design -format ip_catalog -vendor covis -library hls -ipname orb_level_accel -version 1.0 \
  -description "ORB level pass: FAST-9 + NMS corners, 7x7 blur, INTER_LINEAR_EXACT resize; bit-exact with covis golden"
exit
