# Backend selection (--accel auto|board|sim|off) shared by the accelerated APIs.
add_library(covis_accel_legacy STATIC accel.cc accel_fallback.cc)
target_link_libraries(covis_accel_legacy PUBLIC covis_device covis_sim_device)
covis_target_defaults(covis_accel_legacy)

# covis info (needs the FAST and matcher drivers to read the IPs' identity)
target_sources(covis PRIVATE info_command.cc)
target_link_libraries(covis PRIVATE covis_fast_driver covis_cli_accel)
if(TARGET covis_match_driver)
  target_compile_definitions(covis PRIVATE COVIS_HAVE_MATCH_DRIVER=1)
endif()
