# The covis executable. Each subcommand lives in its own *_command.cc beside the module it drives and registers
# itself (COVIS_CLI_COMMAND); list its source here.
add_library(covis_cli_args STATIC args.cc)
target_link_libraries(covis_cli_args PUBLIC covis_core)
covis_target_defaults(covis_cli_args)

add_executable(covis
  main.cc
)
target_link_libraries(covis PRIVATE covis_cli_args covis_fast)
covis_target_defaults(covis)
