# RGB-D SLAM (after Endres et al. 2012): covis::Orb + covis::Matcher features lifted with a Kinect noise model,
# RANSAC rigid motion, a Ceres SE(3) pose graph, a coloured point map and an OctoMap.
find_package(Ceres REQUIRED)
find_package(octomap REQUIRED)

add_library(covis_slam STATIC
  rgbd_camera.cc
  rgbd_list.cc
  rgbd_images.cc
  depth_registration.cc
  depth_noise.cc
  feature_lifting.cc
  front_end.cc
  rigid_ransac.cc
  rigid_refinement.cc
  frame_registration.cc
  loop_candidates.cc
  pose_graph.cc
  pose_graph_optimizer.cc
  point_map.cc
  occupancy_map.cc
  slam_stages.cc
  rgbd_slam.cc
  run.cc
)
target_include_directories(covis_slam SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(covis_slam PUBLIC covis_core covis_accel covis_eval covis_orb covis_match covis_sfm Ceres::ceres
                      PRIVATE ${OCTOMAP_LIBRARIES})
covis_target_defaults(covis_slam)
