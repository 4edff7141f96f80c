# The Verilator twin: harnesses that drive the RTL through its AXI ports, and the HLS kernels' C-simulation runners.
# Without the twin (COVIS_WITH_TWIN=OFF) the twin's options (the accelerator options carry them in every build) and
# the C-simulation runners (plain C++, no Verilator) are built.
if(NOT COVIS_WITH_TWIN)
  covis_add_module_dirs(fast orb match pl)
  return()
endif()
covis_add_module_dirs(common device fast orb match pl)
