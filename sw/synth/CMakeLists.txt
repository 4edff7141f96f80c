add_library(covis_synth STATIC
  scene.cc
  render.cc
  synth_sequence.cc
)
target_link_libraries(covis_synth PUBLIC covis_core)
covis_target_defaults(covis_synth)

