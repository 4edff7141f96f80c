# ORB accelerator driver (device interface + the generated register constants of both ORB IPs), the accelerated
# ORB API with software fallback, and covis::Orb's board / sim / auto backends on it.
if(NOT TARGET covis_orb_level_regs OR NOT TARGET covis_orb_patch_regs)
  message(STATUS "drivers/orb: the ORB register descriptions are not in this tree; no ORB driver")
  return()
endif()
add_library(covis_orb_driver STATIC orb_ip.cc orb_driver.cc accelerated_orb.cc orb_accel_backend.cc)
target_link_libraries(covis_orb_driver PUBLIC covis_accel_legacy covis_device covis_orb covis_orb_level_regs
                      covis_orb_patch_regs)
covis_target_defaults(covis_orb_driver)

# Link covis_orb_accel to make covis::Orb's board / sim / auto backends the accelerated ones: the registration is
# an INTERFACE source, compiled into the linking target itself so no static library can drop it.
add_library(covis_orb_accel INTERFACE)
target_sources(covis_orb_accel INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/orb_accel_registration.cc)
target_link_libraries(covis_orb_accel INTERFACE covis_orb_driver)

target_link_libraries(covis PRIVATE covis_orb_accel)
