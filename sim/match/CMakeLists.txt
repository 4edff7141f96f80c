# The HLS kernel run as C-simulation, fed with the IP's records (match_csim.*: RunMatchCsim, no Verilator).
add_library(covis_match_csim STATIC match_csim.cc)
target_link_libraries(covis_match_csim PUBLIC covis_hls_match_kernel covis_match_records)
covis_target_defaults(covis_match_csim)
if(NOT COVIS_WITH_TWIN)
  return()
endif()

# The Verilator twin of match_accel: the RTL of hw/ip/match driven through its AXI4-Lite and AXI4-Stream ports.
# The build parameters are those of the default IP (LANES 26 Hamming lanes, L2_LANES 12, TRAIN_WORDS 4096); the twin
# reads them back from the LANES / L2_LANES / TRAIN_WORDS registers, so a rebuild with other values needs no code
# change (small values verilate and simulate faster, e.g. -DCOVIS_MATCH_TWIN_LANES=4 -DCOVIS_MATCH_TWIN_L2_LANES=2).
set(COVIS_MATCH_TWIN_LANES 26 CACHE STRING "LANES (Hamming lanes) of the verilated match_accel (>= L2_LANES)")
set(COVIS_MATCH_TWIN_L2_LANES 12 CACHE STRING "L2_LANES of the verilated match_accel (even, >= 2)")
set(COVIS_MATCH_TWIN_TRAIN_WORDS 4096 CACHE STRING "TRAIN_WORDS of the verilated match_accel")
set(COVIS_MATCH_TWIN_PARAMS -GLANES=${COVIS_MATCH_TWIN_LANES} -GL2_LANES=${COVIS_MATCH_TWIN_L2_LANES}
    -GTRAIN_WORDS=${COVIS_MATCH_TWIN_TRAIN_WORDS})

# The verilated model in a library of its own: generated code gets no -Wall -Wextra.
add_library(covis_sim_match_rtl STATIC)
verilate(covis_sim_match_rtl OPT_SLOW ${COVIS_VERILATOR_OPT_SLOW}
  SOURCES ${COVIS_MATCH_LINT_WAIVERS} ${COVIS_MATCH_RTL_SOURCES}
  TOP_MODULE match_accel
  PREFIX Vmatch_accel
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast ${COVIS_MATCH_TWIN_PARAMS})

add_library(covis_sim_match STATIC match_twin.cc)
target_link_libraries(covis_sim_match PUBLIC covis_device covis_match_records PRIVATE covis_sim_match_rtl)
target_include_directories(covis_sim_match PRIVATE
  ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/covis_sim_match_rtl.dir/Vmatch_accel.dir)
covis_target_defaults(covis_sim_match)

# `covis cosim match` is sw/cosim/match_cosim*; the matcher's --accel sim is its driver on the PL twin (sim/pl).
