# The Verilator twin of match_accel: the RTL of hw/ip/match driven through its AXI4-Lite and AXI4-Stream ports.
# The build parameters are those of the default IP (LANES 32, TRAIN_WORDS 4096); the twin reads them
# back from the LANES / TRAIN_WORDS registers, so a rebuild with other values needs no code change.
set(COVIS_MATCH_TWIN_LANES 32 CACHE STRING "LANES of the verilated match_accel (even, >= 2)")
set(COVIS_MATCH_TWIN_TRAIN_WORDS 4096 CACHE STRING "TRAIN_WORDS of the verilated match_accel")
set(COVIS_MATCH_TWIN_PARAMS -GLANES=${COVIS_MATCH_TWIN_LANES} -GTRAIN_WORDS=${COVIS_MATCH_TWIN_TRAIN_WORDS})

# The verilated model in a library of its own: generated code gets no -Wall -Wextra.
add_library(covis_sim_match_rtl STATIC)
verilate(covis_sim_match_rtl
  SOURCES ${COVIS_MATCH_LINT_WAIVERS} ${COVIS_MATCH_RTL_SOURCES}
  TOP_MODULE match_accel
  PREFIX Vmatch_accel
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast ${COVIS_MATCH_TWIN_PARAMS})

add_library(covis_sim_match STATIC match_twin.cc)
target_link_libraries(covis_sim_match PUBLIC covis_core covis_match_regs covis_hls_common PRIVATE covis_sim_match_rtl)
target_include_directories(covis_sim_match PRIVATE
  ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/covis_sim_match_rtl.dir/Vmatch_accel.dir)
covis_target_defaults(covis_sim_match)

# `covis cosim match` lives in the executable. The matcher's "sim" backend is the driver on the PL twin, registered
# by drivers/match/match_engine_registration.cc.
target_sources(covis PRIVATE match_cosim.cc)
target_link_libraries(covis PRIVATE covis_sim_match covis_hls_match covis_match covis_recognize)
