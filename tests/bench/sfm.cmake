# SfM: host CPU time of each stage of the per-stage table on real KITTI 07 frames (covis::Orb, covis::Matcher bf,
# five-point E, linear / optimal triangulation, EPnP RANSAC, one local bundle adjustment).
covis_add_benchmark(sfm_bench SOURCES sfm/sfm_bench.cc LIBS covis_sfm)
