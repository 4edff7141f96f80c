# hw/ip/match RTL: Verilator -Wall lint at the default build and at small / odd lane counts (waivers only in
# hw/ip/match/lint/match.vlt), the generated popcount tree against its generator, and a Yosys front-end check.
if(COVIS_MATCH_RTL_SOURCES)
  foreach(_lanes "26;12" "4;2" "5;3" "32;12")
    list(GET _lanes 0 _h)
    list(GET _lanes 1 _l)
    add_test(NAME match_rtl_lint_${_h}_${_l}
             COMMAND verilator --lint-only -Wall --top-module match_accel -GLANES=${_h} -GL2_LANES=${_l}
                     ${COVIS_MATCH_LINT_WAIVERS} ${COVIS_MATCH_RTL_SOURCES})
    set_tests_properties(match_rtl_lint_${_h}_${_l} PROPERTIES LABELS unit TIMEOUT 120)
  endforeach()
  add_test(NAME match_popcount_fresh
           COMMAND python3 ${PROJECT_SOURCE_DIR}/hw/ip/match/util/gen_popcount.py
                   --check ${PROJECT_SOURCE_DIR}/hw/ip/match/rtl/match_popcount.sv)
  set_tests_properties(match_popcount_fresh PROPERTIES LABELS unit TIMEOUT 60)
  find_program(COVIS_YOSYS yosys)
  if(COVIS_YOSYS)
    list(JOIN COVIS_MATCH_RTL_SOURCES " " _covis_match_rtl_words)
    add_test(NAME match_rtl_yosys_parse
             COMMAND ${COVIS_YOSYS} -q -p "read_verilog -sv ${_covis_match_rtl_words}; hierarchy -check -top match_accel; proc; check -assert")
    set_tests_properties(match_rtl_yosys_parse PROPERTIES LABELS unit TIMEOUT 300)
    # The resource budget of the default IP (LANES 26, L2_LANES 12, TRAIN_WORDS 4096): <= 40 % of an
    # xc7z020's LUTs (21,280), <= 220 DSP48, <= 140 BRAM36, by the full Yosys estimate (~1 min CPU; slow).
    add_test(NAME match_synth_budget
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/synth_match --out ${CMAKE_BINARY_DIR}/synth/match_budget
                     --budget 21280,220,140)
    set_tests_properties(match_synth_budget PROPERTIES LABELS slow TIMEOUT 1800)
  endif()
endif()
