# hw/ip/orb orb_level_accel RTL: Verilator -Wall lint (waivers only in hw/ip/orb/lint/orb_level_accel.vlt) and the
# Yosys SystemVerilog front-end check scripts/synth_orb needs, both in seconds.
if(COVIS_ORB_LEVEL_RTL_SOURCES)
  add_test(NAME orb_level_rtl_lint
           COMMAND verilator --lint-only -Wall --top-module orb_level_accel
                   ${COVIS_ORB_LEVEL_LINT_WAIVERS} ${COVIS_ORB_LEVEL_RTL_SOURCES})
  set_tests_properties(orb_level_rtl_lint PROPERTIES LABELS unit TIMEOUT 120)
  find_program(COVIS_YOSYS yosys)
  if(COVIS_YOSYS)
    list(JOIN COVIS_ORB_LEVEL_RTL_SOURCES " " _covis_orb_level_words)
    add_test(NAME orb_level_rtl_yosys_parse
             COMMAND ${COVIS_YOSYS} -q -p "read_verilog -sv ${_covis_orb_level_words}; hierarchy -check -top orb_level_accel; proc; check -assert")
    set_tests_properties(orb_level_rtl_yosys_parse PROPERTIES LABELS unit TIMEOUT 300)
  endif()
endif()

# The ORB twin top (hw/top/rtl/pl_orb_top.sv + axi_hp_arbiter), with orb_patch when its RTL is in the build.
if(COVIS_ORB_LEVEL_RTL_SOURCES AND EXISTS ${PROJECT_SOURCE_DIR}/hw/top/rtl/pl_orb_top.sv)
  set(_covis_pl_orb_lint_srcs ${PROJECT_SOURCE_DIR}/hw/top/lint/pl_orb_top.vlt ${COVIS_ORB_LEVEL_LINT_WAIVERS}
      ${COVIS_ORB_LEVEL_RTL_SOURCES})
  set(_covis_pl_orb_lint_defs)
  if(COVIS_ORB_PATCH_RTL_SOURCES)
    list(APPEND _covis_pl_orb_lint_srcs ${COVIS_ORB_PATCH_LINT_WAIVERS} ${COVIS_ORB_PATCH_RTL_SOURCES})
    set(_covis_pl_orb_lint_defs +define+PL_ORB_HAS_PATCH)
  endif()
  list(REMOVE_DUPLICATES _covis_pl_orb_lint_srcs)
  set(_top_rtl ${PROJECT_SOURCE_DIR}/hw/top/rtl)
  add_test(NAME pl_orb_top_lint
           COMMAND verilator --lint-only -Wall -I${_top_rtl} ${_covis_pl_orb_lint_defs} ${_covis_pl_orb_lint_srcs}
                   ${_top_rtl}/axil_xbar.sv ${_top_rtl}/axi_hp_pick.sv ${_top_rtl}/axi_hp_id_fifo.sv
                   ${_top_rtl}/axi_hp_arbiter.sv ${_top_rtl}/pl_orb_top.sv --top-module pl_orb_top)
  set_tests_properties(pl_orb_top_lint PROPERTIES LABELS unit TIMEOUT 120)
endif()
