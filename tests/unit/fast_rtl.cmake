# hw/ip/fast RTL: Verilator -Wall lint (waivers only in hw/ip/fast/lint/*.vlt) and a Yosys SystemVerilog front-end
# check (the constructs scripts/synth needs), both in seconds.
find_program(COVIS_YOSYS yosys)
add_test(NAME fast_rtl_lint
         COMMAND verilator --lint-only -Wall --top-module fast_accel
                 ${PROJECT_SOURCE_DIR}/hw/ip/fast/lint/fast_accel.vlt ${COVIS_FAST_RTL_SOURCES})
set_tests_properties(fast_rtl_lint PROPERTIES LABELS unit TIMEOUT 120)
if(COVIS_YOSYS)
  list(JOIN COVIS_FAST_RTL_SOURCES " " _covis_fast_rtl_words)
  add_test(NAME fast_rtl_yosys_parse
           COMMAND ${COVIS_YOSYS} -q -p "read_verilog -sv ${_covis_fast_rtl_words}; hierarchy -check -top fast_accel; proc; check -assert")
  set_tests_properties(fast_rtl_yosys_parse PROPERTIES LABELS unit TIMEOUT 300)
endif()
