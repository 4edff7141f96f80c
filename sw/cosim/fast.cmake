# FAST: golden == HLS C-sim == RTL on one image and the check table (fast_report), `covis cosim fast` (real images)
# and `covis demo-fast` (a generated scene).
target_sources(covis_cosim PRIVATE ${CMAKE_CURRENT_LIST_DIR}/fast_report.cc)
target_link_libraries(covis_cosim PUBLIC covis_fast covis_fast_detector covis_sim_fast)
