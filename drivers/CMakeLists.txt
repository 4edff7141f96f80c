# Device access (board, twin, fakes) and one driver per accelerator.
covis_add_module_dirs(device gpio fast orb match)
