# ORB: speed of covis::Orb (software golden model) against cv::ORB, per-phase profile, and the quality table.
covis_add_benchmark(orb_bench SOURCES orb/orb_bench.cc LIBS covis_orb)

# Prints the quality tables of docs/benchmarks.md (graf homography protocol, KITTI relative rotation, Hamming
# histogram against cv::ORB). Not a test: it reads the real data and takes ~1 minute.
add_executable(orb_quality orb/orb_quality_main.cc)
target_link_libraries(orb_quality PRIVATE covis_orb)
covis_target_defaults(orb_quality)

# The learned-vs-rotationally-symmetric pattern experiment (software only; docs/kernels/orb.md section 7).
add_executable(orb_pattern_experiment orb/orb_pattern_experiment.cc)
target_link_libraries(orb_pattern_experiment PRIVATE covis_orb)
covis_target_defaults(orb_pattern_experiment)

# ORB's KITTI rotation error against cv::ORB on every frame pair with many seeds and paired statistics (bootstrap CI,
# Wilcoxon): cv::ORB, covis, cv::ORB at 64 angle bins, the seed noise floor, optional finer-angle experiment arms.
# Not a test: minutes of CPU.
add_executable(orb_kitti_protocol orb/orb_kitti_protocol.cc)
target_link_libraries(orb_kitti_protocol PRIVATE covis_orb Threads::Threads)
covis_target_defaults(orb_kitti_protocol)
