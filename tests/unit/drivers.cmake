# Driver layer without hardware: the board backend against a fake sysfs/dev tree, the DMA region allocator,
# backend selection, GPIO (fake + the real backend's error paths), deployment artefacts.
covis_add_gtest(uio_platform_test SOURCES drivers/uio_platform_test.cc LIBS covis_device LABELS unit)
if(CMAKE_CROSSCOMPILING_EMULATOR)
  target_compile_definitions(uio_platform_test PRIVATE COVIS_TEST_UNDER_EMULATOR=1)
endif()
covis_add_gtest(region_allocator_test SOURCES drivers/region_allocator_test.cc LIBS covis_device LABELS unit)
covis_add_gtest(accel_test SOURCES drivers/accel_test.cc LIBS covis_fast_detector LABELS unit)
covis_add_gtest(ip_identity_test SOURCES drivers/ip_identity_test.cc LIBS covis_device LABELS unit)
covis_add_gtest(gpio_test SOURCES drivers/gpio_test.cc LIBS covis_gpio LABELS unit)
# The overlay, the block design and scripts/deploy --dry-run checked against each other (reads the source tree).
covis_add_gtest(board_deploy_test SOURCES drivers/board_deploy_test.cc LIBS covis_gpio LABELS unit)
target_compile_definitions(board_deploy_test PRIVATE COVIS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Deployment artefacts (not run against a board here): the overlay compiles with dtc, the overlay and the
# block design's slot Tcl are what hw/util/pl_deploy.py renders from covis_pl.json, the block design runs to its
# end under a Vivado stub in tclsh, scripts/deploy --dry-run prints every step and refuses to run without a board
# (board_deploy_test checks what those files and steps say).
find_program(COVIS_DTC dtc)
if(COVIS_DTC)
  add_test(NAME deploy_overlay_dtc
           COMMAND ${COVIS_DTC} -@ -q -I dts -O dtb -o ${CMAKE_CURRENT_BINARY_DIR}/covis-pl.dtbo
                   ${PROJECT_SOURCE_DIR}/hw/top/deploy/covis-pl.dtso)
  set_tests_properties(deploy_overlay_dtc PROPERTIES LABELS unit)
endif()
add_test(NAME deploy_files_rendered
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/hw/util/pl_deploy.py
                 ${PROJECT_SOURCE_DIR}/hw/top/deploy/covis_pl.json --check)
set_tests_properties(deploy_files_rendered PROPERTIES LABELS unit)
find_program(COVIS_TCLSH NAMES tclsh tclsh8.6)
if(COVIS_TCLSH)
  add_test(NAME deploy_block_design_stub
           COMMAND ${COVIS_TCLSH} ${CMAKE_CURRENT_SOURCE_DIR}/drivers/vivado_stub.tcl
                   ${PROJECT_SOURCE_DIR}/hw/top/deploy/covis_bd.tcl)
  set_tests_properties(deploy_block_design_stub PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "PCW_FPGA0_PERIPHERAL_FREQMHZ 150 .*PCW_GPIO_EMIO_GPIO_ENABLE 1 .*connect_bd_net fast_accel/interrupt irq_concat/In0.*connect_bd_net irq_concat/dout ps7/IRQ_F2P.*set_property CONFIG.C_AUX_RESET_HIGH 1 rst_ps7_150M.*connect_bd_net ps7/GPIO_O rst_ps7_150M/aux_reset_in.*assign_bd_address -offset 0x40000000 -range 64K fast_accel/s_axi_control/Reg.*write_cfgmem .*covis_pl.bit.bin.*block design script completed")
endif()
add_test(NAME deploy_dry_run COMMAND ${PROJECT_SOURCE_DIR}/scripts/deploy --board root@zynq.example --dry-run)
set_tests_properties(deploy_dry_run PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
  "scripts/cross armhf.*scripts/bundle.py --binary [^\n]*/sw/cli/covis [^\n]*--bitstream [^\n]*covis_pl.bit.bin.*scp -rq [^\n]*root@zynq.example:/opt/covis.new/.*install.sh /.*root@zynq.example /opt/covis/covis-pl-load.*covis info --accel board")
add_test(NAME deploy_bundle_dry_run COMMAND ${PROJECT_SOURCE_DIR}/scripts/deploy --bundle ${CMAKE_CURRENT_BINARY_DIR}/bundle --dry-run)
set_tests_properties(deploy_bundle_dry_run PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
  "scripts/cross armhf.*scripts/bundle.py [^\n]*--out [^\n]*/bundle" FAIL_REGULAR_EXPRESSION "ssh|scp")
add_test(NAME deploy_needs_board COMMAND ${PROJECT_SOURCE_DIR}/scripts/deploy --dry-run)
set_tests_properties(deploy_needs_board PROPERTIES LABELS unit WILL_FAIL TRUE)

# covis info on the twin and on a machine without a board.
if(COVIS_WITH_TWIN AND EXISTS ${PROJECT_SOURCE_DIR}/hw/top/rtl/pl_fast_top.sv AND TARGET covis_fast_regs)
  add_test(NAME covis_info_sim COMMAND covis info --accel sim)
  set_tests_properties(covis_info_sim PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "fast_accel +0x40000000.*fast_dma +0x40010000.*fast_framer +0x40020000.*fast_accel: FAST \\(ID 0x46415354\\), identified by ID \\+ VERSION 0x0001[0-9a-f]+, device-tree compatible; MAX_WIDTH [0-9]+.*usable")
endif()
if(COVIS_WITH_TWIN AND EXISTS ${PROJECT_SOURCE_DIR}/hw/top/rtl/pl_match_top.sv AND TARGET covis_match_driver)
  add_test(NAME covis_info_sim_match COMMAND covis info --accel sim)
  set_tests_properties(covis_info_sim_match PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "'match' top.*match_accel +0x40000000.*match_dma +0x40010000.*match_accel: MATC \\(ID 0x4d415443\\), identified by ID \\+ VERSION 0x0002[0-9a-f]+, device-tree compatible; LANES [0-9]+, TRAIN_WORDS [0-9]+.*usable")
endif()
if(COVIS_WITH_TWIN AND EXISTS ${PROJECT_SOURCE_DIR}/hw/top/rtl/pl_orb_top.sv AND TARGET covis_orb_driver)
  add_test(NAME covis_info_sim_orb COMMAND covis info --accel sim)
  set_tests_properties(covis_info_sim_orb PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "'orb' top.*orb_level_accel 0x40000000.*orb_patch_accel 0x40010000.*orb_level_accel \\+ orb_patch_accel: ORB, identified by ID \\+ VERSION 0x0001[0-9a-f]+, device-tree compatible / ID \\+ VERSION 0x0001[0-9a-f]+, device-tree compatible; MAX_WIDTH [0-9]+, MAX_HEIGHT [0-9]+.*usable")
endif()
if(NOT COVIS_WITH_TWIN)
  add_test(NAME covis_info_sim_absent COMMAND covis info --accel sim)
  set_tests_properties(covis_info_sim_absent PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "--accel sim: this covis was built without the Verilator twin")
endif()
add_test(NAME covis_info_no_board COMMAND covis info --uio-root ${CMAKE_CURRENT_BINARY_DIR}/no-board)
set_tests_properties(covis_info_no_board PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "auto -> software \\(no UIO devices")
add_test(NAME covis_info_board_absent COMMAND covis info --accel board --uio-root ${CMAKE_CURRENT_BINARY_DIR}/no-board)
set_tests_properties(covis_info_board_absent PROPERTIES LABELS unit WILL_FAIL TRUE)
add_test(NAME covis_info_help COMMAND covis info --help)
set_tests_properties(covis_info_help PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "--accel auto\\|board\\|sim\\|off")

# The board bundle on an emulated Cortex-A9 Debian system (qemu-system-arm, vexpress-a9): it cross-builds, makes
# the bundle, boots, runs covis info, sfm and recognize inside and compares them with this build's covis.
add_test(NAME board_emulated COMMAND ${PROJECT_SOURCE_DIR}/scripts/board-emulated)
set_tests_properties(board_emulated PROPERTIES LABELS slow TIMEOUT 10800 RUN_SERIAL TRUE
  ENVIRONMENT "COVIS_HOST_BUILD_DIR=${CMAKE_BINARY_DIR};COVIS_DATA_DIR=${COVIS_DATA_DIR};COVIS_EMU_DIR=${CMAKE_CURRENT_BINARY_DIR}/board-emulated")
