# Backend selection (--accel auto|board|sim|off) shared by the accelerated APIs.
add_library(covis_accel STATIC accel.cc)
target_link_libraries(covis_accel PUBLIC covis_device)
covis_target_defaults(covis_accel)

# covis info (needs the FAST driver to read the FAST IP's identity)
target_sources(covis PRIVATE info_command.cc)
target_link_libraries(covis PRIVATE covis_fast_driver covis_cli_accel)
