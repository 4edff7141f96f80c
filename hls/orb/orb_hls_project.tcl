# What the two ORB Vitis HLS scripts (script_level.tcl, script_patch.tcl) share: one project per kernel whose
# testbench (tests/unit/hls_orb/orb_accel_tb.cc) runs both kernels against the golden model, so both projects
# compile the same testbench files; then C-simulation and synthesis. Sourced by the scripts, not run alone.
#
#   orb_hls_project <top> <project name> <max_width>
#
# Environment: OPENCV_PREFIX (default /usr), COVIS_GENERATED (the CMake build's generated dir, for the rotated-test
# ROM header and the constants regs/orb_{level,patch}_consts.h; default build/generated).

set orb_hls_root [file normalize [file join [file dirname [info script]] .. ..]]

proc orb_hls_project {top project max_width} {
  global orb_hls_root
  set root $orb_hls_root
  if {[info exists ::env(OPENCV_PREFIX)]} { set opencv $::env(OPENCV_PREFIX) } else { set opencv /usr }
  if {[info exists ::env(COVIS_GENERATED)]} { set generated $::env(COVIS_GENERATED) } else { set generated build/generated }
  set cflags "-std=c++14 -I$root -I$generated -I$generated/hls/orb -DCOVIS_USE_VENDOR_HLS_HEADERS -DCOVIS_ORB_MAX_WIDTH=$max_width"
  set tbflags "-std=c++20 -I$root -I$generated -I$generated/hls/orb -DCOVIS_USE_VENDOR_HLS_HEADERS -DCOVIS_ORB_MAX_WIDTH=$max_width -DCOVIS_WITH_TWIN=0 -I$opencv/include/opencv4"

  open_project -reset $project
  set_top $top
  add_files $root/hls/orb/$top.cc -cflags $cflags
  # The testbench, the kernels' host-side wrappers (sim/orb), the frame schedule on them (sw/cosim), the record codec
  # (drivers/orb) and the accelerator options the ORB options carry (no platform is opened).
  add_files -tb $root/tests/unit/hls_orb/orb_accel_tb.cc -cflags $tbflags
  foreach f {sim/orb/orb_csim.cc sw/cosim/orb_hls.cc drivers/orb/orb_records.cc sw/accel/accel_options.cc
             drivers/device/uio_platform.cc drivers/device/region_allocator.cc sim/pl/twin_options.cc} {
    add_files -tb $root/$f -cflags $tbflags
  }
  foreach k {orb_level_accel orb_patch_accel} {
    if {$k ne $top} { add_files -tb $root/hls/orb/$k.cc -cflags $tbflags }
  }
  foreach f {orb_options linear_exact_resize orb_pyramid gaussian_blur7 harris_score retain_best orientation
             rbrief_pattern steered_brief orb_golden orb_frame_plan orb_select} {
    add_files -tb $root/sw/orb/$f.cc -cflags $tbflags
  }
  foreach f {sw/fast/fast9.cc sw/fast/fast9_simd.cc sw/core/image_io.cc} { add_files -tb $root/$f -cflags $tbflags }

  open_solution -reset solution1 -flow_target vivado
  set_part xc7z020clg400-1
  create_clock -period 150MHz -name default

  csim_design -ldflags "-L$opencv/lib -lopencv_core -lopencv_imgproc"
  csynth_design
}
