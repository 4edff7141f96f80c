# The kernel's C-simulation runner (no Verilator): the HLS source on the codec's pixel beats and record decoder.
add_library(covis_fast_csim STATIC fast_csim.cc fast_frame.cc)
target_link_libraries(covis_fast_csim PUBLIC covis_fast_records covis_hls_fast_kernel ${OpenCV_LIBS})
covis_target_defaults(covis_fast_csim)

if(NOT COVIS_WITH_TWIN)
  return()
endif()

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

# The twin harness and the generated test scene; the golden == HLS == RTL tools on top of them are sw/cosim.
add_library(covis_sim_fast STATIC fast_twin.cc demo_scene.cc)
target_link_libraries(covis_sim_fast
  PUBLIC covis_core covis_fast_csim covis_fast_records
  PRIVATE covis_fast_vmodel covis_fast_regs)
covis_target_defaults(covis_sim_fast)
