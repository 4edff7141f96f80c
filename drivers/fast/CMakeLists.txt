# The FAST accelerator in raw terms: the record codec (fast_records, std only: shared with the twin harness, the HLS
# C-simulation runner and the tests) and the driver (device interface + generated register constants). The
# vision-side engine with its software fallback is sw/fast (fast_accel_engine).
add_library(covis_fast_records STATIC fast_records.cc)
target_include_directories(covis_fast_records PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(covis_fast_records PUBLIC covis_fast_regs)
covis_target_defaults(covis_fast_records)

add_library(covis_fast_driver STATIC fast_driver.cc)
target_link_libraries(covis_fast_driver PUBLIC covis_device covis_fast_records covis_fast_regs)
covis_target_defaults(covis_fast_driver)
