# Runs hw/top/deploy/covis_bd.tcl in tclsh without Vivado: every block-design command the script calls is a stub
# that prints its arguments, so a test sees the commands in the order Vivado would run them (and a Tcl error, an
# unset variable or a missing generated file stops the run before its last command).
#   tclsh vivado_stub.tcl <path of covis_bd.tcl>
set design [lindex $argv 0]

foreach command {create_project set_property update_ip_catalog create_bd_design apply_bd_automation
                 connect_bd_intf_net connect_bd_net assign_bd_address validate_bd_design save_bd_design
                 make_wrapper add_files launch_runs wait_on_run write_cfgmem current_project get_files} {
  proc $command {args} "puts \[concat $command \$args\]"
}
# Queries answer with the object they name; the one proc_sys_reset is what the AXI automation creates for FCLK0.
foreach query {get_bd_pins get_bd_intf_pins get_bd_addr_segs} {
  proc $query {args} { return [lindex $args end] }
}
proc create_bd_cell {args} {
  puts [concat create_bd_cell $args]
  return [lindex $args end]
}
proc get_bd_cells {args} { return rst_ps7_150M }
# No pin is on a net until the script connects it (the stub keeps no netlist).
proc get_bd_nets {args} { return "" }

set argv [list xc7z020clg400-1 ip_repo]
source $design
puts "block design script completed"
