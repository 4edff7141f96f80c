# The shared command-line pieces: the --accel option helper, option ranges and the output-file checks.
covis_add_gtest(accel_option_test SOURCES cli/accel_option_test.cc LIBS covis_cli_accel LABELS unit)
covis_add_gtest(args_test SOURCES cli/args_test.cc LIBS covis_cli_args LABELS unit)

# A shell script of CLI cases (tests/unit/cli/cases.sh): covis, then ARGS, then its own work folder; it passes
# when it prints "all N cases passed".
function(covis_add_cli_cases name script timeout)
  add_test(NAME ${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script} ${COVIS_CLI_FOR_SCRIPTS} ${ARGN}
                   ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT ${timeout} PASS_REGULAR_EXPRESSION "all [0-9]+ cases passed")
endfunction()

if(TARGET covis)
  # Bad input on the command line of every command: one clear error line and exit 2, before any work.
  covis_add_cli_cases(covis_cli_bad_input bad_input_test.sh 300 $<IF:$<BOOL:${COVIS_WITH_TWIN}>,1,0>)
  # An interrupted or failing covis sfm leaves its --out folder as it was; --force replaces a run as a whole.
  covis_add_cli_cases(covis_cli_interrupted_output interrupted_output_test.sh 600 ${COVIS_DATA_DIR})
  # --accel board without a board in every command: an error naming the device, nothing written; auto falls back.
  covis_add_cli_cases(covis_cli_accel_choice accel_choice_test.sh 600 ${COVIS_DATA_DIR})
endif()
