# The golden model (FAST-9/16 + NMS, SIMD and reference paths) and its output writers.
add_library(covis_fast STATIC
  fast9.cc
  fast9_simd.cc
  fast_output.cc
)
target_link_libraries(covis_fast PUBLIC covis_core)
covis_target_defaults(covis_fast)

# FastDetector: FAST on the FAST IP (board or twin, drivers/fast) with the golden model as fallback, through the
# accelerator seam (sw/accel). Kept apart from covis_fast so that the golden model links no device code.
add_library(covis_fast_detector STATIC fast_detector.cc fast_accel_engine.cc)
target_link_libraries(covis_fast_detector PUBLIC covis_fast covis_accel covis_fast_records PRIVATE covis_fast_driver)
covis_target_defaults(covis_fast_detector)

# `covis fast`: --accel picks the board, the PL twin or software.
