# Shared twin tooling: the `covis cosim <kernel>` dispatcher; each sim/<kernel>/ adds its handler to covis.
target_sources(covis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cosim_command.cc)
