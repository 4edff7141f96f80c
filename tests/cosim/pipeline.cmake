# The demo's cosimulation checks on the twin (sw/pipeline): ORB with the FAST IP per level on the PL twin.
if(COVIS_WITH_TWIN AND TARGET covis_pipeline AND TARGET covis_fast_regs)
  covis_add_gtest(cosim_orb_test SOURCES pipeline/cosim_orb_test.cc LIBS covis_pipeline LABELS cosim TIMEOUT 600)
endif()

# `covis demo` end to end on a short, small sequence (the full default run is scripts/demo): every frame's ORB and
# matcher results checked against the golden software; and its refusal to write into a non-empty folder.
if(TARGET covis_pipeline)
  if(COVIS_WITH_TWIN)  # the demo's default accelerator is the twin
    add_test(NAME covis_demo_cli
             COMMAND covis demo --frames 12 --size 320x240 --out ${CMAKE_CURRENT_BINARY_DIR}/demo-cli --force --quiet)
    set_tests_properties(covis_demo_cli PROPERTIES LABELS cosim TIMEOUT 600
                         PASS_REGULAR_EXPRESSION "PASS: every hardware result equalled the golden software")
  endif()
  set(_covis_demo_accel)
  if(NOT COVIS_WITH_TWIN)
    set(_covis_demo_accel --accel off)  # without it the demo asks for the twin first
  endif()
  add_test(NAME covis_demo_cli_refuses_nonempty_out
           COMMAND covis demo --out ${PROJECT_SOURCE_DIR}/docs --quiet ${_covis_demo_accel})
  set_tests_properties(covis_demo_cli_refuses_nonempty_out PROPERTIES LABELS unit
                       PASS_REGULAR_EXPRESSION "is not empty; pass --force")
endif()
