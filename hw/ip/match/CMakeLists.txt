# The matcher IP: register block generated from data/match.regs.json, RTL in rtl/ (lint waivers in lint/).
covis_regtool(match ${CMAKE_CURRENT_SOURCE_DIR}/data/match.regs.json)

set(COVIS_MATCH_RTL_SOURCES
  ${COVIS_MATCH_REG_TOP_SV}
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/match_add.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/match_pop3.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/match_c63.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/match_popcount.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/match_kbest.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/match_ham_lane.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/match_l2_lane.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/match_core.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/match_accel.sv
  CACHE INTERNAL "matcher IP sources, top last")
set(COVIS_MATCH_LINT_WAIVERS ${CMAKE_CURRENT_SOURCE_DIR}/lint/match.vlt CACHE INTERNAL "matcher Verilator waivers")
