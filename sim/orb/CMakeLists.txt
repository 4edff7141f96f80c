# `covis cosim orb`: golden (sw/orb) == HLS C-sim (hls/orb) == RTL of both ORB IPs in the PL twin through the ORB
# driver (drivers/orb). The twin top itself is sim/pl's "orb".
if(NOT TARGET covis_orb_driver OR NOT TARGET covis_hls_orb)
  message(STATUS "sim/orb: needs drivers/orb and hls/orb; no ORB cosimulation")
  return()
endif()
add_library(covis_sim_orb STATIC orb_cosim.cc)
target_link_libraries(covis_sim_orb PUBLIC covis_orb_driver covis_hls_orb)
covis_target_defaults(covis_sim_orb)

target_sources(covis PRIVATE orb_cosim_command.cc)
target_link_libraries(covis PRIVATE covis_sim_orb)
