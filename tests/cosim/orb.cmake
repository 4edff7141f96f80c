# ORB cosimulation: golden == HLS C-sim == RTL of both ORB IPs in the PL twin through the ORB driver. The default run
# (label cosim) checks two real images and the faults; `covis cosim orb` over the whole data set is labelled slow.
# Only when the PL twin has its "orb" top (sim/pl/pl_orb_twin.cc): without it the twin cannot run the IPs.
if(TARGET covis_sim_orb AND COVIS_WITH_TWIN AND EXISTS ${PROJECT_SOURCE_DIR}/sim/pl/pl_orb_twin.cc)
  covis_add_gtest(orb_twin_test SOURCES orb/orb_twin_test.cc LIBS covis_cosim LABELS cosim TIMEOUT 900)
  add_test(NAME covis_cosim_orb_cli COMMAND covis cosim orb --data ${COVIS_DATA_DIR} --kitti 1 --limit 1
                                            --nfeatures 500)
  set_tests_properties(covis_cosim_orb_cli PROPERTIES LABELS cosim TIMEOUT 600
                       PASS_REGULAR_EXPRESSION "1 image\\(s\\), 0 mismatch\\(es\\)"
                       SKIP_REGULAR_EXPRESSION "none of the ORB test images is there;not a directory")
  add_test(NAME covis_cosim_orb_backpressure_cli
           COMMAND covis cosim orb --data ${COVIS_DATA_DIR} --kitti 1 --limit 1 --nfeatures 500 --backpressure 3)
  set_tests_properties(covis_cosim_orb_backpressure_cli PROPERTIES LABELS cosim TIMEOUT 600
                       PASS_REGULAR_EXPRESSION "1 image\\(s\\), 0 mismatch\\(es\\)"
                       SKIP_REGULAR_EXPRESSION "none of the ORB test images is there;not a directory")
  # The full ORB image set: graf1-6, box, box_in_scene, 20 KITTI frames, the RGB-D pair, 1000 features, with and
  # without stalls.
  add_test(NAME covis_cosim_orb_full COMMAND covis cosim orb --data ${COVIS_DATA_DIR} --phases)
  set_tests_properties(covis_cosim_orb_full PROPERTIES LABELS slow TIMEOUT 3600
                       PASS_REGULAR_EXPRESSION "30 image\\(s\\), 0 mismatch\\(es\\)")
  add_test(NAME covis_cosim_orb_full_backpressure COMMAND covis cosim orb --data ${COVIS_DATA_DIR} --backpressure 11)
  set_tests_properties(covis_cosim_orb_full_backpressure PROPERTIES LABELS slow TIMEOUT 3600
                       PASS_REGULAR_EXPRESSION "30 image\\(s\\), 0 mismatch\\(es\\)")
endif()

# covis orb on the twin: the CLI path (--accel sim through covis::Orb's accelerated engine) prints the fabric time.
if(TARGET covis_sim_orb AND COVIS_WITH_TWIN AND EXISTS ${PROJECT_SOURCE_DIR}/sim/pl/pl_orb_twin.cc)
  add_test(NAME covis_orb_accel_sim_cli COMMAND covis orb --image ${COVIS_DATA_DIR}/opencv-box/box.png --accel sim)
  set_tests_properties(covis_orb_accel_sim_cli PROPERTIES LABELS cosim TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "sim backend.*simulated fabric time: [0-9]+ cycles.*level0.stream="
                       SKIP_REGULAR_EXPRESSION "image file not found")
endif()
