covis_add_gtest(sfm_test
  SOURCES sfm/bundle_adjustment_test.cc sfm/camera_test.cc sfm/pose_manifold_test.cc sfm/reprojection_cost_test.cc sfm/sequence_test.cc sfm/stage_timing_test.cc sfm/two_view_test.cc sfm/visual_odometry_test.cc
  LIBS covis_sfm covis_synth LABELS unit)
covis_add_gtest(sfm_depth_test SOURCES sfm/two_view_depth_test.cc LIBS covis_sfm LABELS unit)
# The full kitti07-mini run (160 frames) takes minutes on a loaded 2-core machine: not in the default set.
covis_add_gtest(sfm_kitti_test SOURCES sfm/kitti_accuracy_test.cc LIBS covis_sfm LABELS slow TIMEOUT 1800)
# Default options on real sequences other than KITTI (7-Scenes redkitchen, 200 frames): slow, like the KITTI run.
covis_add_gtest(sfm_real_test SOURCES sfm/real_sequence_test.cc LIBS covis_sfm LABELS slow TIMEOUT 1800)
