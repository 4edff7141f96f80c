# Driver layer without hardware: the board backend against a fake sysfs/dev tree, the DMA region allocator,
# backend selection, GPIO (fake + the real backend's error paths), deployment artefacts.
covis_add_gtest(uio_platform_test SOURCES drivers/uio_platform_test.cc LIBS covis_device LABELS unit)
covis_add_gtest(region_allocator_test SOURCES drivers/region_allocator_test.cc LIBS covis_device LABELS unit)
covis_add_gtest(accel_test SOURCES drivers/accel_test.cc LIBS covis_fast_driver LABELS unit)
covis_add_gtest(gpio_test SOURCES drivers/gpio_test.cc LIBS covis_gpio LABELS unit)
