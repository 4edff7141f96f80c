# The seam between the vision library and the hardware (sw/accel): options, the Accelerator, the one fallback.
covis_add_gtest(accel_options_test SOURCES accel/accel_options_test.cc LIBS covis_accel LABELS unit)
covis_add_gtest(accelerator_test SOURCES accel/accelerator_test.cc LIBS covis_accel LABELS unit)
covis_add_gtest(kernel_fallback_test SOURCES accel/kernel_fallback_test.cc LIBS covis_accel LABELS unit)

# The layer arrows (scripts/check_layers.py) on this tree, and the checker itself on a tree with a forbidden include.
add_test(NAME layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
         --root ${PROJECT_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS unit)
add_test(NAME layers_checker COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py
         ${PROJECT_SOURCE_DIR}/scripts/check_layers.py)
set_tests_properties(layers_checker PROPERTIES LABELS unit)
