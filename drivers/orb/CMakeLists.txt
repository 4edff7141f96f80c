# ORB accelerator driver in raw terms (device interface, the generated register constants of both ORB IPs, the
# one codec of their memory records). The frame schedule and covis::Orb's accelerated engine on it are
# sw/orb/orb_accel_engine.*.
if(NOT TARGET covis_orb_level_regs OR NOT TARGET covis_orb_patch_regs)
  message(STATUS "drivers/orb: the ORB register descriptions are not in this tree; no ORB driver")
  return()
endif()
add_library(covis_orb_driver STATIC orb_ip.cc orb_driver.cc orb_records.cc)
target_link_libraries(covis_orb_driver PUBLIC covis_device covis_orb_level_regs covis_orb_patch_regs)
covis_target_defaults(covis_orb_driver)
