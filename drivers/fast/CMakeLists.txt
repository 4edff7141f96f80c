# FAST accelerator driver (device interface + generated register constants) and the accelerated FAST API with
# software fallback.
add_library(covis_fast_driver STATIC fast_driver.cc accelerated_fast.cc)
target_link_libraries(covis_fast_driver PUBLIC covis_accel_legacy covis_device covis_fast covis_fast_regs)
covis_target_defaults(covis_fast_driver)
