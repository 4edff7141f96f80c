add_library(covis_core STATIC
  atomic_file.cc
  data_dir.cc
  file_storage_checks.cc
  image_io.cc
  output_folder.cc
  real_images.cc
  stage_table.cc
  text_file.cc
)
target_include_directories(covis_core PUBLIC ${PROJECT_SOURCE_DIR} ${COVIS_GENERATED_DIR})
target_compile_definitions(covis_core PRIVATE COVIS_DEFAULT_DATA_DIR="${COVIS_DATA_DIR}")
target_link_libraries(covis_core PUBLIC ${OpenCV_LIBS} Eigen3::Eigen Threads::Threads)
covis_target_defaults(covis_core)
