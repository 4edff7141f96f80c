# The ARM-side vision library: one folder per concept (COLMAP style), one static library per folder.
add_subdirectory(core)
add_subdirectory(fast)
