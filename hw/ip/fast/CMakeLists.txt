# The FAST corner IP: register block generated from data/fast.regs.json, RTL in rtl/ (lint waivers in lint/).
covis_regtool(fast ${CMAKE_CURRENT_SOURCE_DIR}/data/fast.regs.json)

set(COVIS_FAST_RTL_SOURCES
  ${COVIS_FAST_REG_TOP_SV}
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/fast_line_buffer.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/fast_score.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/fast_nms.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/fast_stage.sv
  ${COVIS_PRIM_FIFO_SV}
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/fast_core.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/fast_accel.sv
  CACHE INTERNAL "FAST IP sources, top last")
