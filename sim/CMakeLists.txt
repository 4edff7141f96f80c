# The Verilator twin: harnesses that drive the RTL through its AXI ports. Without it (COVIS_WITH_TWIN=OFF) only the
# twin's options are built, which the accelerator options carry in every build.
if(NOT COVIS_WITH_TWIN)
  add_subdirectory(pl)
  return()
endif()
covis_add_module_dirs(common device fast orb match pl)
