# The ORB HLS kernels (orb_level_accel: streaming level pass; orb_patch_accel: Harris / describe per keypoint) as
# native C-simulation. Their host-side wrappers (bus-memory runs, per-phase conveniences, the kernels behind the
# driver's calls) are sim/orb/orb_csim.*; the whole frame on them is sw/cosim/orb_hls.*.

# The rotated-test ROM of orb_patch_accel, generated from the golden table (covis::SteeredBriefTable()) by
# hw/ip/orb/util/orb_hls_brief_rom_gen.cc.
set(COVIS_ORB_BRIEF_ROM_DIR ${COVIS_GENERATED_DIR}/hls/orb)
add_custom_command(
  OUTPUT ${COVIS_ORB_BRIEF_ROM_DIR}/orb_brief_rom.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${COVIS_ORB_BRIEF_ROM_DIR}
  COMMAND orb_hls_brief_rom_gen ${COVIS_ORB_BRIEF_ROM_DIR}/orb_brief_rom.h
  DEPENDS orb_hls_brief_rom_gen
  COMMENT "Generating the orb_patch rotated-test ROM header"
  VERBATIM)
add_custom_target(covis_orb_brief_rom DEPENDS ${COVIS_ORB_BRIEF_ROM_DIR}/orb_brief_rom.h)

add_library(covis_hls_orb_kernel STATIC orb_level_accel.cc orb_patch_accel.cc ${COVIS_ORB_BRIEF_ROM_DIR}/orb_brief_rom.h)
target_link_libraries(covis_hls_orb_kernel PUBLIC covis_hls_common covis_orb_level_regs covis_orb_patch_regs)
target_include_directories(covis_hls_orb_kernel PRIVATE ${COVIS_ORB_BRIEF_ROM_DIR})
add_dependencies(covis_hls_orb_kernel covis_orb_brief_rom)
covis_target_defaults(covis_hls_orb_kernel)
# The HLS pragmas and loop labels are for Vitis; g++ only needs to not warn about them.
target_compile_options(covis_hls_orb_kernel PRIVATE -Wno-unknown-pragmas -Wno-unused-label)
