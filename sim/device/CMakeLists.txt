# The twin as an implementation of the device interface (drivers/device/device.h).
add_library(covis_sim_device STATIC sim_platform.cc)
target_link_libraries(covis_sim_device PUBLIC covis_device covis_sim_pl)
covis_target_defaults(covis_sim_device)
