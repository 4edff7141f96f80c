# The Verilator twin: harnesses that drive the RTL through its AXI ports.
covis_add_module_dirs(common device fast orb match pl)
