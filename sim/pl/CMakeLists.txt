# The PL twin: Verilated PL tops (hw/top/rtl) + the PS side in C++ (GP0 master, DDR model on HP0, IRQ_F2P).
set(_pl_rtl ${PROJECT_SOURCE_DIR}/hw/top/rtl)
set(_pl_vargs -Wall -O3 --x-assign fast --x-initial fast -I${_pl_rtl} -I${COVIS_PRIM_RTL_DIR})

# The twin's settings as plain data (no Verilator): the accelerator options carry them in every build.
add_library(covis_twin_options STATIC twin_options.cc)
target_include_directories(covis_twin_options PUBLIC ${PROJECT_SOURCE_DIR})
covis_target_defaults(covis_twin_options)
if(NOT COVIS_WITH_TWIN)
  return()
endif()

# The DDR model behind an HP port, also used alone by the harnesses of single IPs (tests/cosim).
add_library(covis_ddr_model STATIC ddr_model.cc)
target_link_libraries(covis_ddr_model PUBLIC covis_twin_options)
covis_target_defaults(covis_ddr_model)

# Our C++ (full warnings).
add_library(covis_sim_pl STATIC pl_twin.cc)
target_link_libraries(covis_sim_pl PUBLIC covis_ddr_model covis_device covis_sim_pl_models)
covis_target_defaults(covis_sim_pl)

# The Verilated models and the per-top harness instantiations. Verilator 5.006's generated code and runtime
# headers trip -Wunused-parameter; that one warning is waived here, for this target only.
add_library(covis_sim_pl_models STATIC pl_loopback_twin.cc)
target_link_libraries(covis_sim_pl_models PUBLIC covis_twin_options)
target_include_directories(covis_sim_pl_models PUBLIC ${PROJECT_SOURCE_DIR})
covis_target_defaults(covis_sim_pl_models)
target_compile_options(covis_sim_pl_models PRIVATE -Wno-unused-parameter)
verilate(covis_sim_pl_models OPT_SLOW ${COVIS_VERILATOR_OPT_SLOW}
  SOURCES ${_pl_rtl}/axil_xbar.sv ${_pl_rtl}/axis_dma.sv ${_pl_rtl}/pl_loopback_top.sv
  TOP_MODULE pl_loopback_top PREFIX Vpl_loopback_top
  VERILATOR_ARGS ${_pl_vargs})

# The FAST top needs the FAST IP (hw/ip/fast); without it the twin has the loopback top only.
if(COVIS_FAST_RTL_SOURCES AND EXISTS ${PROJECT_SOURCE_DIR}/hw/ip/fast/rtl/fast_accel.sv AND
   EXISTS ${_pl_rtl}/pl_fast_top.sv)
  target_sources(covis_sim_pl_models PRIVATE pl_fast_twin.cc)
  target_compile_definitions(covis_sim_pl_models PUBLIC COVIS_TWIN_HAS_FAST)
  verilate(covis_sim_pl_models OPT_SLOW ${COVIS_VERILATOR_OPT_SLOW}
    SOURCES ${PROJECT_SOURCE_DIR}/hw/top/lint/pl_fast_top.vlt ${COVIS_FAST_RTL_SOURCES} ${_pl_rtl}/axil_xbar.sv ${_pl_rtl}/axis_dma.sv ${_pl_rtl}/axis_video_framer.sv
            ${_pl_rtl}/pl_fast_top.sv
    TOP_MODULE pl_fast_top PREFIX Vpl_fast_top
    VERILATOR_ARGS ${_pl_vargs})
endif()

# The matcher top needs the matcher IP (hw/ip/match); its build parameters are those of the matcher's own twin
# (COVIS_MATCH_TWIN_LANES / _L2_LANES / _TRAIN_WORDS, sim/match), so both twins model the same IP.
if(COVIS_MATCH_RTL_SOURCES AND EXISTS ${_pl_rtl}/pl_match_top.sv)
  if(NOT DEFINED COVIS_MATCH_TWIN_LANES)
    set(COVIS_MATCH_TWIN_LANES 26)
  endif()
  if(NOT DEFINED COVIS_MATCH_TWIN_L2_LANES)
    set(COVIS_MATCH_TWIN_L2_LANES 12)
  endif()
  if(NOT DEFINED COVIS_MATCH_TWIN_TRAIN_WORDS)
    set(COVIS_MATCH_TWIN_TRAIN_WORDS 4096)
  endif()
  target_sources(covis_sim_pl_models PRIVATE pl_match_twin.cc)
  target_compile_definitions(covis_sim_pl_models PUBLIC COVIS_TWIN_HAS_MATCH)
  verilate(covis_sim_pl_models OPT_SLOW ${COVIS_VERILATOR_OPT_SLOW}
    SOURCES ${COVIS_MATCH_LINT_WAIVERS} ${COVIS_MATCH_RTL_SOURCES} ${_pl_rtl}/axil_xbar.sv ${_pl_rtl}/axis_dma.sv
            ${_pl_rtl}/pl_match_top.sv
    TOP_MODULE pl_match_top PREFIX Vpl_match_top
    VERILATOR_ARGS ${_pl_vargs} -GLANES=${COVIS_MATCH_TWIN_LANES} -GL2_LANES=${COVIS_MATCH_TWIN_L2_LANES}
                   -GTRAIN_WORDS=${COVIS_MATCH_TWIN_TRAIN_WORDS})
endif()

# The ORB top needs orb_level (hw/ip/orb); orb_patch joins it when its RTL is in the build (PL_ORB_HAS_PATCH, slot 1),
# otherwise the crossbar answers slot 1 with DECERR.
if(COVIS_ORB_LEVEL_RTL_SOURCES AND EXISTS ${_pl_rtl}/pl_orb_top.sv)
  set(_orb_srcs ${COVIS_ORB_LEVEL_LINT_WAIVERS} ${COVIS_ORB_LEVEL_RTL_SOURCES})
  set(_orb_vargs ${_pl_vargs} -I${_pl_rtl})
  if(COVIS_ORB_PATCH_RTL_SOURCES)
    list(APPEND _orb_srcs ${COVIS_ORB_PATCH_LINT_WAIVERS} ${COVIS_ORB_PATCH_RTL_SOURCES})
    list(APPEND _orb_vargs +define+PL_ORB_HAS_PATCH)
    target_compile_definitions(covis_sim_pl_models PUBLIC COVIS_TWIN_ORB_HAS_PATCH)
  endif()
  list(REMOVE_DUPLICATES _orb_srcs)
  target_sources(covis_sim_pl_models PRIVATE pl_orb_twin.cc)
  target_compile_definitions(covis_sim_pl_models PUBLIC COVIS_TWIN_HAS_ORB)
  verilate(covis_sim_pl_models OPT_SLOW ${COVIS_VERILATOR_OPT_SLOW}
    SOURCES ${PROJECT_SOURCE_DIR}/hw/top/lint/pl_orb_top.vlt ${_orb_srcs} ${_pl_rtl}/axil_xbar.sv
            ${_pl_rtl}/axi_hp_pick.sv ${_pl_rtl}/axi_hp_arbiter.sv ${_pl_rtl}/pl_orb_top.sv
    TOP_MODULE pl_orb_top PREFIX Vpl_orb_top
    VERILATOR_ARGS ${_orb_vargs})
endif()
