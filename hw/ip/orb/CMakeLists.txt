# The ORB IPs: orb_level_accel (streaming level pass: FAST + NMS corners, 7x7 blur, linear-exact resize) and
# orb_patch_accel (Harris / moments + angle + steered BRIEF on keypoint patches). Register blocks generated from
# data/*.regs.json, RTL in rtl/ (lint waivers in lint/).
covis_regtool(orb_level ${CMAKE_CURRENT_SOURCE_DIR}/data/orb_level.regs.json)

# orb_level_accel: the FAST IP's FAST + NMS stage (fast_stage and its line buffer, score and NMS) is instantiated,
# not copied (hw/ip/fast).
set(COVIS_ORB_LEVEL_RTL_SOURCES
  ${COVIS_ORB_LEVEL_REG_TOP_SV}
  ${PROJECT_SOURCE_DIR}/hw/ip/fast/rtl/fast_line_buffer.sv
  ${PROJECT_SOURCE_DIR}/hw/ip/fast/rtl/fast_score.sv
  ${PROJECT_SOURCE_DIR}/hw/ip/fast/rtl/fast_nms.sv
  ${PROJECT_SOURCE_DIR}/hw/ip/fast/rtl/fast_stage.sv
  ${COVIS_PRIM_FIFO_SV}
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_sdp_ram.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_axi_reader.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_row_writer.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_axi_write_mux.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_packer.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_blur7.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_resize.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_level_core.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_level_accel.sv
  CACHE INTERNAL "orb_level IP sources, top last")
set(COVIS_ORB_LEVEL_LINT_WAIVERS ${CMAKE_CURRENT_SOURCE_DIR}/lint/orb_level_accel.vlt
    CACHE INTERNAL "orb_level Verilator waivers")

# orb_patch_accel: register block, RTL sources (top last), and the rotated-test ROM generator.
covis_regtool(orb_patch ${CMAKE_CURRENT_SOURCE_DIR}/data/orb_patch.regs.json)
# rtl/orb_brief_rom.sv and rtl/orb_brief_extent.sv are generated from the golden table by util/orb_brief_rom_gen
# (committed so that lint, synthesis and the twins need no build step; ctest orb_brief_rom_check fails when stale).
set(COVIS_ORB_PATCH_RTL_SOURCES
  ${COVIS_ORB_PATCH_REG_TOP_SV}
  ${COVIS_PRIM_FIFO_SV}
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_brief_rom.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_brief_extent.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_patch_buf.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_moments_umax.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_moments.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_harris.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_brief.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_patch_writer.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_patch_fetch.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_patch_core.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/orb_patch_accel.sv
  CACHE INTERNAL "orb_patch IP sources, top last")
set(COVIS_ORB_PATCH_LINT_WAIVERS ${CMAKE_CURRENT_SOURCE_DIR}/lint/orb_patch_accel.vlt
    CACHE INTERNAL "orb_patch Verilator waivers")

add_executable(orb_brief_rom_gen util/orb_brief_rom_gen.cc)
target_link_libraries(orb_brief_rom_gen PRIVATE covis_orb covis_orb_patch_regs)
covis_target_defaults(orb_brief_rom_gen)
# The HLS kernel's copy of the same ROM, a C++ header generated at build time (hls/orb/CMakeLists.txt).
add_executable(orb_hls_brief_rom_gen util/orb_hls_brief_rom_gen.cc)
target_link_libraries(orb_hls_brief_rom_gen PRIVATE covis_orb)
covis_target_defaults(orb_hls_brief_rom_gen)
add_custom_target(orb_brief_rom_update
  COMMAND orb_brief_rom_gen ${CMAKE_CURRENT_SOURCE_DIR}/rtl
  COMMENT "regenerating hw/ip/orb/rtl/orb_brief_{rom,extent}.sv from covis::SteeredBriefTable()")
