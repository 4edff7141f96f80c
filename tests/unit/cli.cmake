# The shared command-line pieces: the --accel option helper, option ranges and the output-file checks.
covis_add_gtest(accel_option_test SOURCES cli/accel_option_test.cc LIBS covis_cli_accel LABELS unit)
covis_add_gtest(args_test SOURCES cli/args_test.cc LIBS covis_cli_args LABELS unit)

# Bad input on the command line of every command: one clear error line and exit 2, before any work.
if(TARGET covis)
  add_test(NAME covis_cli_bad_input
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.sh ${COVIS_CLI_FOR_SCRIPTS} ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input
            $<IF:$<BOOL:${COVIS_WITH_TWIN}>,1,0>)
  set_tests_properties(covis_cli_bad_input PROPERTIES LABELS unit TIMEOUT 300 PASS_REGULAR_EXPRESSION "all [0-9]+ cases passed")
endif()

# An interrupted or failing covis sfm leaves its --out folder as it was; --force replaces a run as a whole.
if(TARGET covis)
  add_test(NAME covis_cli_interrupted_output
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupted_output_test.sh ${COVIS_CLI_FOR_SCRIPTS} ${COVIS_DATA_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/cli_interrupted_output)
  set_tests_properties(covis_cli_interrupted_output PROPERTIES LABELS unit TIMEOUT 600 PASS_REGULAR_EXPRESSION "all [0-9]+ cases passed")
endif()

# --accel board without a board in every command: an error naming the device, nothing written; auto falls back.
if(TARGET covis)
  add_test(NAME covis_cli_accel_choice
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/accel_choice_test.sh ${COVIS_CLI_FOR_SCRIPTS} ${COVIS_DATA_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/cli_accel_choice)
  set_tests_properties(covis_cli_accel_choice PROPERTIES LABELS unit TIMEOUT 600 PASS_REGULAR_EXPRESSION "all [0-9]+ cases passed")
endif()
