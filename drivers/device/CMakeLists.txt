# The device layer: the interface (device.h), the board backend (UIO + u-dma-buf), the PG021 DMA, the region
# allocator, the IP identity check. It knows no vision and no twin (sim/device implements device.h for the twin).
add_library(covis_device STATIC
  axi_dma.cc
  ip_identity.cc
  region_allocator.cc
  uio_platform.cc
)
target_include_directories(covis_device PUBLIC ${PROJECT_SOURCE_DIR} ${COVIS_GENERATED_DIR})
target_link_libraries(covis_device PUBLIC Threads::Threads)
covis_target_defaults(covis_device)
