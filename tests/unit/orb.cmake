# ORB golden model and covis::Orb (sw/orb). One suite per source file; all are fast enough for the default run.
set(_orb_tests
  orb_options_test
  linear_exact_resize_test
  orb_pyramid_test
  gaussian_blur7_test
  harris_score_test
  retain_best_test
  orientation_test
  steered_brief_test
  orb_golden_test
  orb_frame_plan_test
  orb_select_test
  orb_test
  orb_quality_test
  orb_quality_stats_test
  orb_features_io_test
)
foreach(_t ${_orb_tests})
  covis_add_gtest(${_t} SOURCES orb/${_t}.cc LIBS covis_orb LABELS unit)
endforeach()
