# The ARM-side vision library: one folder per concept (COLMAP style), one static library per folder.
covis_add_module_dirs(core accel fast orb match features geometry sfm rgbd slam recognize eval synth cosim pipeline)
