# Matcher accelerator driver (device interface + generated register constants) and the accelerated k-NN engine
# with software fallback, registered as covis::Matcher's "sim" and "board" backends.
if(TARGET covis_match_regs)
  add_library(covis_match_driver STATIC match_driver.cc match_accelerator.cc accelerated_match.cc)
  target_link_libraries(covis_match_driver PUBLIC covis_accel_legacy covis_device covis_match covis_match_regs)
  covis_target_defaults(covis_match_driver)

  target_sources(covis PRIVATE match_engine_registration.cc)
  target_link_libraries(covis PRIVATE covis_match_driver)
endif()
