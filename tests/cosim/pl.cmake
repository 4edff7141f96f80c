# The PL twin: crossbar, stream DMA and DDR model through the device interface (loopback top), and the FAST
# accelerator through the driver when the FAST RTL is in the build.
covis_add_gtest(pl_twin_test SOURCES pl/pl_twin_test.cc LIBS covis_device LABELS cosim TIMEOUT 300)
