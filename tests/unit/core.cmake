# sw/core helpers: the one hex spelling of messages, the shared list of real test images.
covis_add_gtest(hex_test SOURCES core/hex_test.cc LIBS covis_core LABELS unit)
covis_add_gtest(real_images_test SOURCES core/real_images_test.cc LIBS covis_core LABELS unit)
