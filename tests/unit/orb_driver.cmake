# The ORB driver (drivers/orb) and covis::Orb's accelerated engine (sw/orb/orb_accel_engine.*) without Verilator:
# the record codec, the frame schedule on a fake platform whose two IPs are C++ models of the contract's memory
# formats (reference kernels on the golden phase functions, and hls/orb's C-simulation), the fallback paths, and
# covis::Orb's factory.
if(TARGET covis_orb_driver)
  covis_add_gtest(orb_records_test SOURCES orb_driver/orb_records_test.cc LIBS covis_orb_driver LABELS unit)
  covis_add_gtest(orb_driver_test
    SOURCES orb_driver/orb_driver_test.cc orb_driver/fake_orb_platform.cc
    LIBS covis_orb covis_orb_level_regs covis_orb_patch_regs
    LABELS unit)
  covis_add_gtest(orb_accel_backend_test
    SOURCES orb_driver/orb_accel_backend_test.cc
    LIBS covis_orb
    LABELS unit)
  if(TARGET covis_sim_orb)
    covis_add_gtest(orb_driver_hls_test
      SOURCES orb_driver/orb_driver_hls_test.cc orb_driver/fake_orb_platform.cc orb_driver/hls_orb_kernels.cc
      LIBS covis_orb covis_sim_orb
      LABELS unit)
  endif()
endif()
