# The matcher IP's records (match_records.h: the one codec of its streams, shared by the driver, the twin harness
# and the HLS C-simulation wrapper) and its driver. covis::Matcher's accelerated engine (sw/match) runs on it.
if(TARGET covis_match_regs)
  add_library(covis_match_records STATIC match_records.cc)
  target_include_directories(covis_match_records PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(covis_match_records PUBLIC covis_match_regs)
  covis_target_defaults(covis_match_records)

  add_library(covis_match_driver STATIC match_driver.cc)
  target_link_libraries(covis_match_driver PUBLIC covis_device covis_match_records)
  covis_target_defaults(covis_match_driver)
endif()
