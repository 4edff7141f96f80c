# The covis executable: main.cc dispatches to the commands, one thin file each under commands/ (argument parsing,
# the module's options, the call, the exit code); what a command does lives in its module. Commands register
# themselves (command.h), and every command file is listed here, so the whole command line is in this folder.
add_library(covis_cli_args STATIC args.cc)
target_link_libraries(covis_cli_args PUBLIC covis_core)
covis_target_defaults(covis_cli_args)

# The --accel option shared by every command that runs a kernel (accel_option.h).
add_library(covis_cli_accel STATIC accel_option.cc)
target_link_libraries(covis_cli_accel PUBLIC covis_cli_args covis_accel)
covis_target_defaults(covis_cli_accel)

add_executable(covis main.cc
  commands/demo_command.cc
  commands/eval_command.cc
  commands/fast_command.cc
  commands/info_command.cc
  commands/match_command.cc
  commands/orb_command.cc
  commands/recognize_command.cc
  commands/sfm_command.cc
  commands/slam_command.cc
  commands/synth_command.cc
)
target_link_libraries(covis PRIVATE covis_cli_args covis_cli_accel covis_eval covis_fast_detector covis_match covis_orb
                      covis_pipeline covis_recognize covis_sfm covis_slam covis_synth)
covis_target_defaults(covis)

# The commands that exist to drive the twin: `covis cosim <kernel>` and the FAST-only check `covis demo-fast`.
if(COVIS_WITH_TWIN)
  target_sources(covis PRIVATE
    commands/cosim_command.cc
    commands/cosim_fast_command.cc
    commands/cosim_match_command.cc
    commands/cosim_orb_command.cc
    commands/demo_fast_command.cc
  )
  target_link_libraries(covis PRIVATE covis_cosim)
endif()
