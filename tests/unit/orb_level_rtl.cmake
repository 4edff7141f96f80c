# hw/ip/orb orb_level_accel RTL: Verilator -Wall lint (waivers only in hw/ip/orb/lint/orb_level_accel.vlt) and the
# Yosys SystemVerilog front-end check scripts/synth_orb needs, both in seconds.
if(COVIS_ORB_LEVEL_RTL_SOURCES)
  covis_rtl_checks(orb_level_rtl TOP orb_level_accel YOSYS
                   WAIVERS ${COVIS_ORB_LEVEL_LINT_WAIVERS} SOURCES ${COVIS_ORB_LEVEL_RTL_SOURCES})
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
  covis_rtl_checks(pl_orb_top TOP pl_orb_top VERILATOR_ARGS -I${_top_rtl} ${_covis_pl_orb_lint_defs}
                   SOURCES ${_covis_pl_orb_lint_srcs} ${_top_rtl}/axil_xbar.sv ${_top_rtl}/axi_hp_pick.sv
                           ${_top_rtl}/axi_hp_arbiter.sv ${_top_rtl}/pl_orb_top.sv)
endif()
