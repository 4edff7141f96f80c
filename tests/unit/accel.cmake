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

# The board's build: without the twin (and without Verilator: find_package(verilator) would fail) the library,
# drivers, pipelines and CLI configure and build, and the CLI says `--accel sim` is not in it. Slow: a second build.
# A twin-less tree is that build already (its covis_info_sim_absent checks the CLI).
if(COVIS_WITH_TWIN)
  add_test(NAME twin_less_build
           COMMAND bash -c "set -e; b='${CMAKE_CURRENT_BINARY_DIR}/twin-less'; \
cmake -S '${PROJECT_SOURCE_DIR}' -B \"$b\" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCOVIS_WITH_TWIN=OFF \
-DCOVIS_BUILD_TESTS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_verilator=ON >/dev/null; \
cmake --build \"$b\" --parallel 2 >/dev/null; \
\"$b/sw/cli/covis\" info --accel sim 2>&1 | grep -q 'built without the Verilator twin'; \
\"$b/sw/cli/covis\" info --accel off")
  set_tests_properties(twin_less_build PROPERTIES LABELS slow TIMEOUT 5400
                       PASS_REGULAR_EXPRESSION "every kernel runs in software")
endif()
