# Primitives every covis RTL block shares (OpenTitan's hw/ip/prim in spirit): the one FIFO and the AXI port-list
# macros (rtl/prim_axi_ports.svh). Verilator 5.006 finds an `include only through -I (not beside the including
# file), so every Verilator and Yosys call over covis RTL passes -I${COVIS_PRIM_RTL_DIR}.
set(COVIS_PRIM_RTL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/rtl CACHE INTERNAL "include dir of the shared RTL primitives")
set(COVIS_PRIM_FIFO_SV ${CMAKE_CURRENT_SOURCE_DIR}/rtl/prim_fifo_sync.sv CACHE INTERNAL "the shared FIFO")
