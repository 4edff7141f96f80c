# The device layer: interface (device.h), the twin backend, the board backend (UIO + u-dma-buf), the factory.
add_library(covis_device STATIC
  axi_dma.cc
  region_allocator.cc
  sim_platform.cc
  uio_platform.cc
)
target_link_libraries(covis_device PUBLIC covis_core covis_sim_pl)
covis_target_defaults(covis_device)
