# hw/util/regtool.py (the per-kernel stale-doc checks regtool_<kernel>_doc come from covis_regtool()). The test also
# compares the build's generated files with the descriptions and compiles each <ip>_consts.h as C++14 (the HLS
# kernels' dialect) with the JSON's values as static_asserts.
add_test(NAME regtool_test COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regtool_test.py)
set_tests_properties(regtool_test PROPERTIES LABELS unit ENVIRONMENT
  "COVIS_SOURCE_DIR=${PROJECT_SOURCE_DIR};COVIS_GENERATED_DIR=${COVIS_GENERATED_DIR};COVIS_CXX=${CMAKE_CXX_COMPILER}")
