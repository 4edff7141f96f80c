# The tools that exist to hold the models to each other: golden (sw/) == HLS C-simulation == RTL on the Verilator
# twin (sim/), per kernel, with their tables and the `covis cosim <kernel>` / demo commands. Library covis_cosim;
# each kernel adds its sources and commands in sw/cosim/<kernel>.cmake. Needs the twin.
if(NOT COVIS_WITH_TWIN)
  return()
endif()

add_library(covis_cosim STATIC)
covis_target_defaults(covis_cosim)
covis_include_module_files()
target_link_libraries(covis PRIVATE covis_cosim)
