find_package(octomap REQUIRED)
covis_add_gtest(slam_test
  SOURCES slam/rigid_ransac_test.cc slam/feature_lifting_test.cc slam/pose_graph_test.cc slam/rgbd_list_test.cc
          slam/bad_input_test.cc slam/maps_and_stages_test.cc slam/slam_synthetic_test.cc slam/rgbd_pair_test.cc
  LIBS covis_slam covis_synth ${OCTOMAP_LIBRARIES} LABELS unit)
# 100 real frames of 7-Scenes against the KinectFusion poses (a few seconds).
covis_add_gtest(slam_real_test SOURCES slam/redkitchen_test.cc LIBS covis_slam ${OCTOMAP_LIBRARIES} LABELS cosim TIMEOUT 600)
