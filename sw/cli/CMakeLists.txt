# The covis executable. Each subcommand lives in its own *_command.cc beside the module it drives, registers
# itself with COVIS_CLI_COMMAND, and is added from that module's CMakeLists.txt:
#   target_sources(covis PRIVATE fast_command.cc)
#   target_link_libraries(covis PRIVATE covis_fast)
add_library(covis_cli_args STATIC args.cc)
target_link_libraries(covis_cli_args PUBLIC covis_core)
covis_target_defaults(covis_cli_args)

add_executable(covis main.cc)
target_link_libraries(covis PRIVATE covis_cli_args)
covis_target_defaults(covis)

# The --accel option shared by every subcommand (accel_option.h); links the driver layer.
add_library(covis_cli_accel STATIC accel_option.cc)
target_link_libraries(covis_cli_accel PUBLIC covis_cli_args covis_accel covis_accel_legacy covis_gpio)
covis_target_defaults(covis_cli_accel)
