# Test labels (ctest -L): unit = fast checks, cosim = golden == HLS C-sim == RTL on real data,
# slow = long suites left out of the default run.
#
# covis_add_gtest(<name> SOURCES <files...> LIBS <libs...> LABELS <labels...> [TIMEOUT s])
function(covis_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} covis_test_support GTest::gtest GTest::gmock GTest::gtest_main)
  covis_target_defaults(${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  if(COVIS_SANITIZE)
    # ASan/UBSan code runs 3-5x slower; the timeouts guard against hangs, not against slowness.
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 5")
  endif()
  set(_discovery_timeout 5)  # gtest_discover_tests' default
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    # Likewise under user-mode QEMU (scripts/test-armhf): the translated armhf code takes about 12x the native CPU
    # time (covis sfm, 20 KITTI frames), more on a loaded machine; listing a binary's tests starts QEMU too.
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 10")
    set(_discovery_timeout 60)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT ${_discovery_timeout}
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
               SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
               ENVIRONMENT "COVIS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# What a shell or Python test runs to start covis: the binary itself, or in a cross build with an emulator
# (CMAKE_CROSSCOMPILING_EMULATOR, e.g. qemu-arm) a wrapper that starts it through the emulator. CMake puts the
# emulator in front of a test command that names an executable target, not in front of what a script starts.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "' '" _covis_emulator_words)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/covis-emulated
       CONTENT "#!/bin/sh\nexec '${_covis_emulator_words}' '$<TARGET_FILE:covis>' \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(COVIS_CLI_FOR_SCRIPTS ${CMAKE_CURRENT_BINARY_DIR}/covis-emulated)
else()
  set(COVIS_CLI_FOR_SCRIPTS $<TARGET_FILE:covis>)
endif()

add_library(covis_test_support STATIC support/test_data.cc)
target_link_libraries(covis_test_support PUBLIC covis_core GTest::gtest)
covis_target_defaults(covis_test_support)

add_subdirectory(unit)
add_subdirectory(cosim)
if(COVIS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
