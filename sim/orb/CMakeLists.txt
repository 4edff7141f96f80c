# The host side of the ORB HLS kernels: their C-simulation on a bus memory with the driver's register values, and
# both kernels behind the ORB driver's calls (sim/orb/orb_csim.h). The twin top with the ORB IPs is sim/pl's "orb";
# `covis cosim orb` is sw/cosim.
if(NOT TARGET covis_orb_driver OR NOT TARGET covis_hls_orb_kernel)
  message(STATUS "sim/orb: needs drivers/orb and hls/orb; no ORB C-simulation harness")
  return()
endif()
add_library(covis_sim_orb STATIC orb_csim.cc)
target_link_libraries(covis_sim_orb PUBLIC covis_orb_driver covis_hls_orb_kernel ${OpenCV_LIBS})
covis_target_defaults(covis_sim_orb)
