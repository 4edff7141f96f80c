# FAST cosimulation: golden == HLS C-sim == RTL twin. The default run (label cosim) covers every real image at
# t = 20, a subset at 7 and 40 and under stalls, and the synthetic edge cases.
covis_add_gtest(fast_twin_test SOURCES fast/fast_twin_test.cc LIBS covis_sim_fast covis_fast_regs LABELS cosim
                TIMEOUT 900)
