# The FAST Verilator twin: the RTL of hw/ip/fast verilated into covis_fast_vmodel (generated code, no project
# warning flags), and the harness covis_sim_fast that drives it only through its AXI ports.
option(COVIS_SIM_TRACE "Build the Verilator twins with FST tracing (TwinOptions::trace_path)" OFF)

add_library(covis_fast_vmodel STATIC)
set(_covis_fast_vargs -Wall -O3 --x-assign fast --x-initial fast -I${COVIS_PRIM_RTL_DIR}
    ${PROJECT_SOURCE_DIR}/hw/ip/fast/lint/fast_accel.vlt)
if(COVIS_SIM_TRACE)
  verilate(covis_fast_vmodel SOURCES ${COVIS_FAST_RTL_SOURCES} TOP_MODULE fast_accel PREFIX Vfast_accel
           OPT_SLOW ${COVIS_VERILATOR_OPT_SLOW} VERILATOR_ARGS ${_covis_fast_vargs} TRACE_FST)
  target_compile_definitions(covis_fast_vmodel PUBLIC COVIS_SIM_TRACE=1)
else()
  verilate(covis_fast_vmodel SOURCES ${COVIS_FAST_RTL_SOURCES} TOP_MODULE fast_accel PREFIX Vfast_accel
           OPT_SLOW ${COVIS_VERILATOR_OPT_SLOW} VERILATOR_ARGS ${_covis_fast_vargs})
endif()
set_target_properties(covis_fast_vmodel PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(covis_sim_fast STATIC fast_twin.cc fast_report.cc demo_scene.cc)
target_link_libraries(covis_sim_fast
  PUBLIC covis_core covis_fast covis_hls_fast
  PRIVATE covis_fast_vmodel covis_fast_regs)
covis_target_defaults(covis_sim_fast)

# `covis cosim fast` (handler for sim/common's dispatcher) and `covis demo`.
target_sources(covis PRIVATE fast_cosim.cc demo_command.cc)
target_link_libraries(covis PRIVATE covis_sim_fast)
