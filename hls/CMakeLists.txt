# HLS C++ kernels, built natively as C-simulation.
covis_add_module_dirs(common fast orb match)
