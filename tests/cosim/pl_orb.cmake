# The "orb" PL top (orb_level + orb_patch on one HP port) through the device interface; needs the orb_level RTL.
if(COVIS_WITH_TWIN AND COVIS_ORB_LEVEL_RTL_SOURCES AND EXISTS ${PROJECT_SOURCE_DIR}/hw/top/rtl/pl_orb_top.sv)
  covis_add_gtest(pl_orb_twin_test SOURCES pl/pl_orb_twin_test.cc
                  LIBS covis_device covis_sim_device covis_orb covis_orb_level_regs $<$<TARGET_EXISTS:covis_orb_patch_regs>:covis_orb_patch_regs>
                  LABELS cosim TIMEOUT 600)
endif()
