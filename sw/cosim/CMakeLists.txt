# The golden == HLS C-sim == RTL tools: the demo's checked matcher (cosim_matcher: every accelerated k-NN compared
# with the exact software search, on the board or the twin), ORB's whole frame on its HLS C-simulation (orb_hls: no
# Verilator, so in every build) and, with the twin, the checks `covis cosim <kernel>` runs (FAST adds its sources in
# sw/cosim/fast.cmake). The one part of sw/ besides the seam and the CLI that includes sim/.
add_library(covis_cosim STATIC cosim_matcher.cc orb_hls.cc)
target_link_libraries(covis_cosim PUBLIC covis_core covis_accel covis_match covis_orb covis_sim_orb)
covis_target_defaults(covis_cosim)

if(COVIS_WITH_TWIN)
  target_sources(covis_cosim PRIVATE orb_cosim.cc match_cosim.cc)
  target_link_libraries(covis_cosim PUBLIC covis_sim_device covis_sim_match covis_match_csim covis_recognize)
  covis_include_module_files()
endif()
