# 3-D object recognition by correspondence grouping, on PCL. PCL stays private to this library: its headers are
# included only by the .cc files here (and pcl_stages.h, internal), so users compile against PCL-free headers.
set(CMAKE_FIND_PACKAGE_TARGETS_GLOBAL ON)  # PCL's imported targets must resolve where covis_recognize is linked
find_package(PCL 1.13 REQUIRED COMPONENTS common io features filters kdtree search recognition registration)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_library(covis_recognize STATIC
  cloud_io.cc
  cloud_ops.cc
  correspondence_search.cc
  icp_refine.cc
  recognition_report.cc
  recognizer.cc
  shot_features.cc
)
target_link_libraries(covis_recognize
  PUBLIC covis_core
  PRIVATE pcl_common pcl_io pcl_features pcl_filters pcl_kdtree pcl_search pcl_recognition pcl_registration
          OpenMP::OpenMP_CXX)
covis_target_defaults(covis_recognize)

# "exact" and "accel" searches through covis::Matcher (sw/match is added before this folder).
if(TARGET covis_match)
  target_sources(covis_recognize PRIVATE matcher_search.cc)
  target_link_libraries(covis_recognize PUBLIC covis_match)
  target_compile_definitions(covis_recognize PRIVATE COVIS_RECOGNIZE_HAVE_MATCHER=1)
endif()

