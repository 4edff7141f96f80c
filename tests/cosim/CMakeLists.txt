# Cosimulation suites (golden == HLS C-sim == RTL); each kernel registers its own in tests/cosim/<kernel>.cmake.
covis_include_module_files()
