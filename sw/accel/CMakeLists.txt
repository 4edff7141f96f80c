# The seam between the vision library and the hardware: the accelerator options every kernel's options carry,
# the Accelerator (board or twin platforms, shared by the kernels, with their fault state) and the one fallback
# to software, and what `covis info` reports of a platform. With the kernels' accelerated engines
# (sw/<k>/<k>_accel_engine.*) it is the only part of sw/ that includes drivers/ (and, with the twin, sim/device).
add_library(covis_accel STATIC accel_options.cc accelerator.cc kernel_fallback.cc platform_report.cc reset_line.cc)
target_link_libraries(covis_accel PUBLIC covis_core covis_device covis_gpio covis_twin_options
                      PRIVATE covis_fast_driver covis_match_driver covis_orb_driver)
if(COVIS_WITH_TWIN)
  target_link_libraries(covis_accel PUBLIC covis_sim_device)
  target_compile_definitions(covis_accel PRIVATE COVIS_WITH_TWIN=1)
else()
  target_compile_definitions(covis_accel PRIVATE COVIS_WITH_TWIN=0)
endif()
covis_target_defaults(covis_accel)
