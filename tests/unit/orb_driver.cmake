# The ORB driver (drivers/orb) without Verilator: its frame schedule on a fake platform whose two IPs are C++ models
# of the contract's memory formats (reference kernels on the golden phase functions, and hls/orb's C-simulation),
# the fallback paths, and covis::Orb's backend registry.
if(TARGET covis_orb_driver)
  covis_add_gtest(orb_driver_test
    SOURCES orb_driver/orb_driver_test.cc orb_driver/fake_orb_platform.cc
    LIBS covis_orb_driver covis_orb_level_regs covis_orb_patch_regs
    LABELS unit)
  covis_add_gtest(orb_accel_backend_test
    SOURCES orb_driver/orb_accel_backend_test.cc
    LIBS covis_orb_accel
    LABELS unit)
  if(TARGET covis_hls_orb)
    covis_add_gtest(orb_driver_hls_test
      SOURCES orb_driver/orb_driver_hls_test.cc orb_driver/fake_orb_platform.cc orb_driver/hls_orb_kernels.cc
      LIBS covis_orb_driver covis_hls_orb
      LABELS unit)
  endif()
endif()
