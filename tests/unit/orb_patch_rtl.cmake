# hw/ip/orb orb_patch_accel: Verilator -Wall lint (waivers only in hw/ip/orb/lint/orb_patch_accel.vlt), a Yosys
# SystemVerilog front-end check, and the committed rotated-test ROM == what the golden table generates.
if(COVIS_ORB_PATCH_RTL_SOURCES)
  covis_rtl_checks(orb_patch_rtl TOP orb_patch_accel YOSYS
                   WAIVERS ${COVIS_ORB_PATCH_LINT_WAIVERS} SOURCES ${COVIS_ORB_PATCH_RTL_SOURCES})
  add_test(NAME orb_brief_rom_check
           COMMAND orb_brief_rom_gen --check ${PROJECT_SOURCE_DIR}/hw/ip/orb/rtl)
  set_tests_properties(orb_brief_rom_check PROPERTIES LABELS unit TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "all 64 bins reproduced by the quadrant fold")
endif()
