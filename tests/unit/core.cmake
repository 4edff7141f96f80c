# sw/core helpers: the one hex spelling of messages, the shared list of real test images.
covis_add_gtest(hex_test SOURCES core/hex_test.cc LIBS covis_core LABELS unit)
covis_add_gtest(real_images_test SOURCES core/real_images_test.cc LIBS covis_core LABELS unit)
# Bounded reading of the text files covis parses, and image headers checked before decoding.
covis_add_gtest(text_file_test SOURCES core/text_file_test.cc LIBS covis_core LABELS unit)
covis_add_gtest(image_header_test SOURCES core/image_header_test.cc LIBS covis_core LABELS unit)
# Outputs written whole: one file through a temporary sibling, a report folder through a staging folder.
covis_add_gtest(atomic_file_test SOURCES core/atomic_file_test.cc LIBS covis_core LABELS unit)
covis_add_gtest(output_folder_test SOURCES core/output_folder_test.cc LIBS covis_core LABELS unit)
# The checks made of OpenCV FileStorage files before OpenCV reads them (declared matrix sizes, NUL bytes).
covis_add_gtest(file_storage_checks_test SOURCES core/file_storage_checks_test.cc LIBS covis_core LABELS unit)
