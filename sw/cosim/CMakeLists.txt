# The golden == HLS == RTL tools: the demo's checked matcher (cosim_matcher: every accelerated k-NN compared with
# the exact software search) and `covis cosim match` on real data (match_cosim: golden, HLS C-sim, RTL twin). The
# one part of sw/ besides the seam and the CLI that includes sim/.
add_library(covis_cosim STATIC cosim_matcher.cc)
target_link_libraries(covis_cosim PUBLIC covis_core covis_accel covis_match)
covis_target_defaults(covis_cosim)

if(COVIS_WITH_TWIN)
  target_sources(covis_cosim PRIVATE match_cosim.cc)
  target_link_libraries(covis_cosim PUBLIC covis_sim_match covis_match_csim covis_recognize)
  target_sources(covis PRIVATE match_cosim_command.cc)
  target_link_libraries(covis PRIVATE covis_cosim covis_cli_args)
endif()
