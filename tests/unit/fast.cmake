covis_add_gtest(fast9_test SOURCES fast9_test.cc LIBS covis_fast LABELS unit)
covis_add_gtest(fast9_reference_test SOURCES fast9_reference_test.cc LIBS covis_fast LABELS slow TIMEOUT 1200)

# fast9_simd.cc three ways: native intrinsics, OpenCV's portable C++ emulation, and the scalar fallback.
covis_add_gtest(fast9_simd_test SOURCES fast9_simd_test.cc LIBS covis_fast LABELS unit)
foreach(_variant emulated scalar)
  covis_add_gtest(fast9_simd_${_variant}_test
    SOURCES fast9_simd_test.cc ${PROJECT_SOURCE_DIR}/sw/fast/fast9.cc ${PROJECT_SOURCE_DIR}/sw/fast/fast9_simd.cc
    LIBS covis_core LABELS unit)
endforeach()
target_compile_definitions(fast9_simd_emulated_test PRIVATE CV_FORCE_SIMD128_CPP)
target_compile_definitions(fast9_simd_scalar_test PRIVATE COVIS_FAST9_SCALAR)

covis_add_gtest(fast_accel_test SOURCES fast_accel_test.cc LIBS covis_fast_csim covis_fast LABELS unit)

# Synthesizable-style check over hls/ (host-only files excluded, see the script's header), its self-test on
# embedded bad/good snippets, and a fixture file whose exact violation count must be reported.
set(_covis_synth_check ${PROJECT_SOURCE_DIR}/hls/util/check_synthesizable.py)
add_test(NAME hls_check_synthesizable COMMAND ${Python3_EXECUTABLE} ${_covis_synth_check} ${PROJECT_SOURCE_DIR}/hls)
add_test(NAME hls_check_synthesizable_self_test COMMAND ${Python3_EXECUTABLE} ${_covis_synth_check} --self-test)
add_test(NAME hls_check_synthesizable_fixture
         COMMAND ${Python3_EXECUTABLE} ${_covis_synth_check} ${PROJECT_SOURCE_DIR}/hls/util/testdata/bad_kernel.cc)
set_tests_properties(hls_check_synthesizable hls_check_synthesizable_self_test hls_check_synthesizable_fixture
                     PROPERTIES LABELS unit TIMEOUT 60)
set_tests_properties(hls_check_synthesizable_fixture PROPERTIES
                     PASS_REGULAR_EXPRESSION "1 file\\(s\\), 8 violation\\(s\\)")
# The stream codec (drivers/fast/fast_records) against the kernel's record packing and the register map.
covis_add_gtest(fast_csim_test SOURCES fast_csim_test.cc LIBS covis_fast_csim covis_fast LABELS unit)

# The Vitis-style testbench of hls/fast/script.tcl (the kernel against cv::FAST), built and run here too (exit
# status 0 = pass).
add_executable(fast_accel_tb ${PROJECT_SOURCE_DIR}/hls/fast/fast_accel_tb.cc)
target_link_libraries(fast_accel_tb PRIVATE covis_hls_fast_kernel ${OpenCV_LIBS})
covis_target_defaults(fast_accel_tb)
add_test(NAME fast_accel_tb COMMAND fast_accel_tb)
set_tests_properties(fast_accel_tb PROPERTIES LABELS unit TIMEOUT 120)
covis_add_gtest(fast_output_test SOURCES fast_output_test.cc LIBS covis_fast LABELS unit)

# `covis fast` end to end (exit codes, messages, CSV/overlay output, --force, sw == hls [== rtl]).
add_test(NAME fast_command_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fast_command_test.py
                 $<IF:$<BOOL:${COVIS_WITH_TWIN}>,--twin,--no-twin> ${COVIS_CLI_FOR_SCRIPTS} ${COVIS_DATA_DIR})
set_tests_properties(fast_command_test PROPERTIES LABELS unit TIMEOUT 300)
