# Matcher (sw/match): golden k-NN == cv::BFMatcher, bf engine == golden, filters, covis::Matcher.
covis_add_gtest(match_test
  SOURCES match/real_descriptors.cc
          match/knn_golden_test.cc
          match/bf_engine_test.cc
          match/quantize_test.cc
          match/knn_filters_test.cc
          match/matcher_test.cc
  LIBS covis_match
  LABELS unit
  TIMEOUT 300)

# The same on real SHOT352 descriptors (needs covis_recognize for SHOT; PCL's tutorial pair).
covis_add_gtest(match_shot_test
  SOURCES match/quantize_shot_test.cc
  LIBS covis_match covis_recognize
  LABELS unit
  TIMEOUT 300)

# `covis match` end to end on two real images (skipped, exit 77, when the data is missing).
if(TARGET covis)
  set(_graf ${COVIS_DATA_DIR}/oxford-graf)
  add_test(NAME match_cli_images
    COMMAND sh -c "test -f ${_graf}/graf1.png || exit 77; \"$0\" match --query ${_graf}/graf1.png --train ${_graf}/graf3.png --backend bf --k 2 --ratio 0.8 --cross-check --csv ${CMAKE_CURRENT_BINARY_DIR}/match_cli.csv --force && head -1 ${CMAKE_CURRENT_BINARY_DIR}/match_cli.csv"
            ${COVIS_CLI_FOR_SCRIPTS})
  set_tests_properties(match_cli_images PROPERTIES LABELS unit SKIP_RETURN_CODE 77
    PASS_REGULAR_EXPRESSION "backend bf, k 2.*kept [1-9][0-9]* matches.*query,rank,train,distance")
  add_test(NAME match_cli_errors
    COMMAND sh -c "\"$0\" match --query /nonexistent.png --train /nonexistent.yml; test $? -eq 2 && \"$0\" match --help"
            ${COVIS_CLI_FOR_SCRIPTS})
  set_tests_properties(match_cli_errors PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "does not exist.*usage: covis match")
endif()
