# The main demo: the synthetic sequence through the SfM pipeline with the accelerators in the twin, every hardware
# result checked against the golden software (cosim_orb, sw/cosim/cosim_matcher), and the report folder.
add_library(covis_pipeline STATIC
  cosim_orb.cc
  demo.cc
)
target_link_libraries(covis_pipeline
  PUBLIC covis_core covis_orb covis_match covis_cosim covis_fast_detector covis_sfm covis_synth)
covis_target_defaults(covis_pipeline)

