# hw/ip/fast RTL: Verilator -Wall lint (waivers only in hw/ip/fast/lint/*.vlt) and a Yosys SystemVerilog front-end
# check (the constructs scripts/synth needs), both in seconds (covis_rtl_checks, hw/util/CMakeLists.txt).
covis_rtl_checks(fast_rtl TOP fast_accel YOSYS
                 WAIVERS ${PROJECT_SOURCE_DIR}/hw/ip/fast/lint/fast_accel.vlt SOURCES ${COVIS_FAST_RTL_SOURCES})
