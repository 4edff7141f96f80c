# The golden == HLS C-sim == RTL tools: each kernel's whole computation on its HLS C-simulation, the checks
# `covis cosim <kernel>` and the cosim tests run, with their tables and the demo-fast command. Library covis_cosim;
# FAST adds its sources in sw/cosim/fast.cmake. Needs the twin.
if(NOT COVIS_WITH_TWIN)
  return()
endif()

add_library(covis_cosim STATIC orb_hls.cc orb_cosim.cc)
target_link_libraries(covis_cosim PUBLIC covis_orb covis_sim_orb covis_sim_device)
covis_target_defaults(covis_cosim)
covis_include_module_files()
