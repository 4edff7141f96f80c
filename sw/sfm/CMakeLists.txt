find_package(Ceres REQUIRED)

add_library(covis_sfm STATIC
  camera.cc
  sequence.cc
  front_end.cc
  stage_timing.cc
  bundle_adjustment.cc
  pose_manifold.cc
  visual_odometry.cc
  vo_initialisation.cc
  vo_tracking.cc
  vo_keyframe.cc
  vo_fusion.cc
  vo_culling.cc
  export.cc
  run.cc
)
target_link_libraries(covis_sfm PUBLIC covis_core covis_geometry covis_eval covis_orb covis_match Ceres::ceres)
covis_target_defaults(covis_sfm)

