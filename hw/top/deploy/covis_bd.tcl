# Vivado block design for the covis PL on a Zynq-7000 (NOT run here: needs Vivado; open tools cannot build a
# bitstream). Usage, from this folder:
#   vivado -mode batch -source covis_bd.tcl -tclargs <part> <path to exported fast_accel IP repo>
# e.g. xc7z020clg400-1 (PYNQ-Z2 / Zybo Z7-20). It builds what hw/top/rtl/pl_fast_top.sv models in the twin:
#   PS7: M_AXI_GP0 (control), S_AXI_HP0 (64-bit, DDR), IRQ_F2P, FCLK_CLK0, one EMIO GPIO (the PL reset)
#   slot fast_accel   (HLS export of hls/fast, or the RTL of hw/ip/fast packaged as IP)
#   slot fast_dma     (AXI DMA, simple mode, length register 23 bits, MM2S 8-bit, S2MM 32-bit)
#   slot fast_framer  (hw/top/rtl/axis_video_framer.sv packaged as IP)
#   slot match_accel  (HLS export of hls/match, or hw/ip/match packaged as IP; what pl_match_top.sv models)
#   slot match_dma    (AXI DMA, simple mode, length register 23 bits, MM2S 64-bit, S2MM 64-bit)
# The slots' GP0 addresses, their IRQ_F2P bits and the FCLK0 rate come from covis_pl_slots.tcl, which
# hw/util/pl_deploy.py renders from covis_pl.json together with the device-tree overlay covis-pl.dtso, so the two
# cannot disagree. The twin models each accelerator in a top of its own (slot 0 and 1 there); the drivers find
# devices by UIO name, so the addresses may differ between the twin and the board.

set part [lindex $argv 0]
set ip_repo [lindex $argv 1]
if {$part eq "" || $ip_repo eq ""} {
  puts "usage: vivado -mode batch -source covis_bd.tcl -tclargs <part> <ip repo>"
  exit 2
}

source [file join [file dirname [file normalize [info script]]] covis_pl_slots.tcl]

create_project covis_pl ./covis_pl -part $part -force
set_property ip_repo_paths [list $ip_repo] [current_project]
update_ip_catalog
create_bd_design covis_pl

# Processing system: one GP master, one HP slave, fabric interrupts, FCLK0, one EMIO GPIO for the PL reset.
set ps [create_bd_cell -type ip -vlnv xilinx.com:ip:processing_system7 ps7]
set_property -dict [list \
  CONFIG.PCW_USE_M_AXI_GP0 {1} \
  CONFIG.PCW_USE_S_AXI_HP0 {1} \
  CONFIG.PCW_S_AXI_HP0_DATA_WIDTH {64} \
  CONFIG.PCW_USE_FABRIC_INTERRUPT {1} \
  CONFIG.PCW_IRQ_F2P_INTR {1} \
  CONFIG.PCW_FPGA0_PERIPHERAL_FREQMHZ $covis_fclk0_mhz \
  CONFIG.PCW_EN_CLK0_PORT {1} \
  CONFIG.PCW_EN_RST0_PORT {1} \
  CONFIG.PCW_GPIO_EMIO_GPIO_ENABLE {1} \
  CONFIG.PCW_GPIO_EMIO_GPIO_IO {1} \
] $ps
apply_bd_automation -rule xilinx.com:bd_rule:processing_system7 -config {make_external "FIXED_IO, DDR"} $ps

set fast [create_bd_cell -type ip -vlnv covis:hls:fast_accel:1.0 fast_accel]
set dma [create_bd_cell -type ip -vlnv xilinx.com:ip:axi_dma fast_dma]
set_property -dict [list \
  CONFIG.c_include_sg {0} \
  CONFIG.c_sg_length_width {23} \
  CONFIG.c_m_axi_mm2s_data_width {64} \
  CONFIG.c_m_axis_mm2s_tdata_width {8} \
  CONFIG.c_m_axi_s2mm_data_width {64} \
  CONFIG.c_s_axis_s2mm_tdata_width {32} \
  CONFIG.c_mm2s_burst_size {16} \
  CONFIG.c_s2mm_burst_size {16} \
] $dma
set framer [create_bd_cell -type ip -vlnv covis:user:axis_video_framer:1.0 fast_framer]
set match [create_bd_cell -type ip -vlnv covis:hls:match_accel:1.0 match_accel]
set match_dma [create_bd_cell -type ip -vlnv xilinx.com:ip:axi_dma match_dma]
set_property -dict [list \
  CONFIG.c_include_sg {0} \
  CONFIG.c_sg_length_width {23} \
  CONFIG.c_m_axi_mm2s_data_width {64} \
  CONFIG.c_m_axis_mm2s_tdata_width {64} \
  CONFIG.c_m_axi_s2mm_data_width {64} \
  CONFIG.c_s_axis_s2mm_tdata_width {64} \
  CONFIG.c_mm2s_burst_size {16} \
  CONFIG.c_s2mm_burst_size {16} \
] $match_dma

# Control: GP0 -> interconnect -> the register windows.
covis_slot_control
# Data: every DMA master -> HP0 (one 64-bit port shared, as the twin's DDR model assumes per top).
foreach master {fast_dma/M_AXI_MM2S fast_dma/M_AXI_S2MM match_dma/M_AXI_MM2S match_dma/M_AXI_S2MM} {
  apply_bd_automation -rule xilinx.com:bd_rule:axi4 \
    -config [list Slave /ps7/S_AXI_HP0 Clk "/ps7/FCLK_CLK0 ($covis_fclk0_mhz MHz)"] [get_bd_intf_pins $master]
}

# Streams: DMA MM2S -> framer -> FAST src; FAST corners -> DMA S2MM.
connect_bd_intf_net [get_bd_intf_pins fast_dma/M_AXIS_MM2S] [get_bd_intf_pins fast_framer/in]
connect_bd_intf_net [get_bd_intf_pins fast_framer/out] [get_bd_intf_pins fast_accel/src]
connect_bd_intf_net [get_bd_intf_pins fast_accel/corners] [get_bd_intf_pins fast_dma/S_AXIS_S2MM]
# Matcher: DMA MM2S (train + query rows) -> match src; match knn (result beats) -> DMA S2MM.
connect_bd_intf_net [get_bd_intf_pins match_dma/M_AXIS_MM2S] [get_bd_intf_pins match_accel/src]
connect_bd_intf_net [get_bd_intf_pins match_accel/knn] [get_bd_intf_pins match_dma/S_AXIS_S2MM]

# Interrupts: one IRQ_F2P bit per slot that has one (covis_pl.json).
covis_slot_interrupts

# PL reset: EMIO GPIO 0 (Linux: line 54 of the PS GPIO controller, label zynq_gpio; covis --reset-gpio
# zynq_gpio:54) drives the auxiliary reset of the processor-system reset block the AXI automation created for
# FCLK0, whose outputs reset the interconnects, the IPs and the DMAs. Active high: the EMIO output reads 0 from PS
# reset until Linux requests the line, so the PL runs whether or not the line is ever used, and
# gpio::ResetLineOptions defaults to active high to match.
set pl_reset [get_bd_cells -filter {VLNV =~ "xilinx.com:ip:proc_sys_reset:*"}]
if {[llength $pl_reset] != 1} {
  puts "covis_bd.tcl: expected the one processor-system reset of FCLK0, found '$pl_reset'"
  exit 1
}
set_property CONFIG.C_AUX_RESET_HIGH {1} $pl_reset
connect_bd_net [get_bd_pins ps7/GPIO_O] [get_bd_pins $pl_reset/aux_reset_in]
# Every slot's reset input on that block's peripheral reset, so the line brings back what has no soft reset: the
# HLS IPs (ap_ctrl_hs has no reset bit: an IP stuck inside a frame keeps waiting for its stream) and the framer.
# The AXI automation ties only the resets it associates with a control port's clock; covis_slot_resets ties the
# rest and stops on a reset wired elsewhere.
covis_slot_resets $pl_reset

# Fixed addresses (the drivers find devices by name; the overlay lists the same addresses).
covis_slot_addresses

validate_bd_design
save_bd_design
make_wrapper -files [get_files covis_pl.bd] -top
add_files -norecurse ./covis_pl/covis_pl.gen/sources_1/bd/covis_pl/hdl/covis_pl_wrapper.v
launch_runs impl_1 -to_step write_bitstream -jobs 2
wait_on_run impl_1
# .bit -> .bit.bin, the format the Zynq FPGA manager loads (the overlay's firmware-name)
write_cfgmem -force -format bin -interface smapx32 -disablebitswap \
  -loadbit "up 0 ./covis_pl/covis_pl.runs/impl_1/covis_pl_wrapper.bit" ./covis_pl.bit.bin
