# hw/ip/orb orb_patch_accel: Verilator -Wall lint (waivers only in hw/ip/orb/lint/orb_patch_accel.vlt), a Yosys
# SystemVerilog front-end check, and the committed rotated-test ROM == what the golden table generates.
if(COVIS_ORB_PATCH_RTL_SOURCES)
  add_test(NAME orb_patch_rtl_lint
           COMMAND verilator --lint-only -Wall --top-module orb_patch_accel
                   ${COVIS_ORB_PATCH_LINT_WAIVERS} ${COVIS_ORB_PATCH_RTL_SOURCES})
  set_tests_properties(orb_patch_rtl_lint PROPERTIES LABELS unit TIMEOUT 120)
  find_program(COVIS_YOSYS yosys)
  if(COVIS_YOSYS)
    list(JOIN COVIS_ORB_PATCH_RTL_SOURCES " " _covis_orb_patch_rtl_words)
    add_test(NAME orb_patch_rtl_yosys_parse
             COMMAND ${COVIS_YOSYS} -q -p "read_verilog -sv ${_covis_orb_patch_rtl_words}; hierarchy -check -top orb_patch_accel; proc; check -assert")
    set_tests_properties(orb_patch_rtl_yosys_parse PROPERTIES LABELS unit TIMEOUT 300)
  endif()
  add_test(NAME orb_brief_rom_check
           COMMAND orb_brief_rom_gen --check ${PROJECT_SOURCE_DIR}/hw/ip/orb/rtl)
  set_tests_properties(orb_brief_rom_check PROPERTIES LABELS unit TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "all 64 bins reproduced by the quadrant fold")
endif()
