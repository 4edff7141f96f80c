# ORB: the integer golden model of the ORB accelerator (one file per phase), covis::Orb, the cv::Feature2D the
# rest of covis uses (the software backend runs the golden model itself), and its accelerated engine: the frame
# schedule on the ORB driver (drivers/orb) through the accelerator seam (sw/accel).
add_library(covis_orb STATIC
  orb_options.cc
  linear_exact_resize.cc
  orb_pyramid.cc
  gaussian_blur7.cc
  harris_score.cc
  retain_best.cc
  orientation.cc
  rbrief_pattern.cc
  steered_brief.cc
  orb_golden.cc
  orb_frame_plan.cc
  orb_select.cc
  orb_backend.cc
  orb_accel_engine.cc
  orb.cc
  orb_quality.cc
  orb_quality_stats.cc
  orb_features_io.cc
)
target_link_libraries(covis_orb PUBLIC covis_core covis_fast covis_accel covis_orb_driver)
# The pyramid and blur loops are written for the auto-vectoriser (plain integer loops over rows); -O3 lets GCC
# vectorise loops whose trip count is only known at run time, which -O2's cheap cost model skips.
target_compile_options(covis_orb PRIVATE $<$<CONFIG:Release>:-O3>)
covis_target_defaults(covis_orb)

