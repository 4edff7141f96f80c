add_library(covis_geometry STATIC
  triangulation.cc
  two_view.cc
)
target_link_libraries(covis_geometry PUBLIC covis_core)
covis_target_defaults(covis_geometry)
