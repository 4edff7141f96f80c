# FAST cosimulation: golden == HLS C-sim == RTL twin. The default run (label cosim) covers every real image at
# t = 20, a subset at 7 and 40 and under stalls, and the synthetic edge cases.
if(NOT COVIS_WITH_TWIN)
  return()
endif()
covis_add_gtest(fast_twin_test SOURCES fast/fast_twin_test.cc LIBS covis_sim_fast covis_fast covis_fast_regs
                LABELS cosim TIMEOUT 900)
# The full sweeps (every real image at t = 7 and 40, and under stalls): label slow, left out of the default run.
covis_add_gtest(fast_twin_sweep_test SOURCES fast/fast_twin_sweep_test.cc LIBS covis_sim_fast covis_fast
                LABELS slow TIMEOUT 3600)

# The CLI front ends of the same check: `covis demo-fast` (generated scene, no data needed) and `covis cosim fast`.
add_test(NAME covis_demo_fast_cli COMMAND covis demo-fast --size 160x120 --threshold 15 --backpressure 3)
set_tests_properties(covis_demo_fast_cli PROPERTIES LABELS cosim PASS_REGULAR_EXPRESSION "PASS: golden, HLS and RTL agree")
add_test(NAME covis_cosim_fast_cli COMMAND covis cosim fast --data ${COVIS_DATA_DIR} --limit 2 --threshold 30)
set_tests_properties(covis_cosim_fast_cli PROPERTIES LABELS cosim
                     PASS_REGULAR_EXPRESSION "2 image\\(s\\), 0 mismatch\\(es\\)"
                     SKIP_REGULAR_EXPRESSION "none of the FAST test images is there;not a directory")
add_test(NAME covis_cosim_unknown_kernel COMMAND covis cosim nosuchkernel)
set_tests_properties(covis_cosim_unknown_kernel PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "unknown cosim kernel 'nosuchkernel' \\(known: [a-z, ]*fast")
