# Recognition (sw/recognize): cloud I/O, SHOT352 front end, correspondence-grouping pipeline on the real PCL data.
covis_add_gtest(cloud_io_test SOURCES recognize/cloud_io_test.cc LIBS covis_recognize LABELS unit)
covis_add_gtest(shot_features_test SOURCES recognize/shot_features_test.cc LIBS covis_recognize LABELS unit)
covis_add_gtest(recognizer_test SOURCES recognize/recognizer_test.cc LIBS covis_recognize LABELS unit)
