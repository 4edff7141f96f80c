# The golden == HLS C-sim == RTL tools: each kernel's whole computation on its HLS C-simulation, the checks
# `covis cosim <kernel>` and the cosim tests run, and the command handlers (registered with sim/common's
# dispatcher). The HLS side builds everywhere; the RTL side needs the Verilator twin.
add_library(covis_cosim STATIC orb_hls.cc)
target_link_libraries(covis_cosim PUBLIC covis_orb covis_sim_orb)
covis_target_defaults(covis_cosim)
if(COVIS_WITH_TWIN)
  target_sources(covis_cosim PRIVATE orb_cosim.cc)
  target_link_libraries(covis_cosim PUBLIC covis_sim_device)
  target_sources(covis PRIVATE orb_cosim_command.cc)
  target_link_libraries(covis PRIVATE covis_cosim covis_cli_args)
endif()
