# hw/util/regtool.py (the per-kernel stale-doc checks regtool_<kernel>_doc come from covis_regtool()).
add_test(NAME regtool_test COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regtool_test.py)
set_tests_properties(regtool_test PROPERTIES LABELS unit ENVIRONMENT "COVIS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
