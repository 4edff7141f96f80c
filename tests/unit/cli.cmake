# The shared command-line pieces: the --accel option helper.
covis_add_gtest(accel_option_test SOURCES cli/accel_option_test.cc LIBS covis_cli_accel LABELS unit)
