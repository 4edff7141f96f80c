# The PL top of the twin (and the RTL half of the board design): GP0 crossbar, stream DMAs, framers, the IPs.
# Lint: Verilator -Wall over each top, as a unit test.
if(COVIS_BUILD_TESTS)
  set(_top_rtl ${CMAKE_CURRENT_SOURCE_DIR}/rtl)
  add_test(NAME hw_top_lint_loopback
           COMMAND verilator --lint-only -Wall -I${_top_rtl} -I${COVIS_PRIM_RTL_DIR} ${_top_rtl}/axil_xbar.sv ${_top_rtl}/axis_dma.sv
                   ${_top_rtl}/pl_loopback_top.sv --top-module pl_loopback_top)
  set_tests_properties(hw_top_lint_loopback PROPERTIES LABELS unit)
  if(COVIS_FAST_RTL_SOURCES AND EXISTS ${_top_rtl}/pl_fast_top.sv)
    add_test(NAME hw_top_lint_fast
             COMMAND verilator --lint-only -Wall -I${_top_rtl} -I${COVIS_PRIM_RTL_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/lint/pl_fast_top.vlt ${COVIS_FAST_RTL_SOURCES} ${_top_rtl}/axil_xbar.sv
                     ${_top_rtl}/axis_dma.sv ${_top_rtl}/axis_video_framer.sv ${_top_rtl}/pl_fast_top.sv
                     --top-module pl_fast_top)
    set_tests_properties(hw_top_lint_fast PROPERTIES LABELS unit)
  endif()
  if(COVIS_MATCH_RTL_SOURCES AND EXISTS ${_top_rtl}/pl_match_top.sv)
    add_test(NAME hw_top_lint_match
             COMMAND verilator --lint-only -Wall -I${_top_rtl} -I${COVIS_PRIM_RTL_DIR} ${COVIS_MATCH_LINT_WAIVERS} ${COVIS_MATCH_RTL_SOURCES}
                     ${_top_rtl}/axil_xbar.sv ${_top_rtl}/axis_dma.sv ${_top_rtl}/pl_match_top.sv
                     --top-module pl_match_top)
    set_tests_properties(hw_top_lint_match PROPERTIES LABELS unit)
  endif()
endif()
