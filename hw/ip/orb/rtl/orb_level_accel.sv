// orb_level_accel: the streaming level pass of the ORB accelerator (FAST-9 + NMS corners inside the edge, the 7x7
// blur, the INTER_LINEAR_EXACT resize to the next level), with the port list of a Vitis HLS export: ap_ctrl_hs on
// the AXI4-Lite "control" bundle and one 64-bit AXI4 master m_axi_gmem (INCR bursts of 1..16 beats, never across
// 4 KiB; only the signals a Zynq HP port needs, the rest are constants). Registers: docs/kernels/orb_level.md
// (generated from hw/ip/orb/data/orb_level.regs.json); behaviour: docs/kernels/orb.md, "Hardware".
`include "prim_axi_ports.svh"

module orb_level_accel #(
  parameter int unsigned MAX_WIDTH  = orb_level_reg_pkg::MaxWidthDefault,
  parameter int unsigned MAX_HEIGHT = orb_level_reg_pkg::MaxHeightDefault,
  parameter int unsigned C_S_AXI_CONTROL_ADDR_WIDTH = orb_level_reg_pkg::AddressBits,
  parameter int unsigned C_S_AXI_CONTROL_DATA_WIDTH = 32
) (
  `PRIM_HLS_CTRL_PORTS,
  `PRIM_HLS_GMEM_PORTS
);

  `PRIM_HLS_AP_SIGNALS
  logic [31:0] src_addr, src_stride, width, height, threshold, edge_arg, corner_addr, corner_capacity, blur_addr, blur_stride, next_addr, next_stride, next_width, next_height, coef_addr, corner_count, status, cycles;

  orb_level_reg_top #(.MAX_WIDTH(MAX_WIDTH), .MAX_HEIGHT(MAX_HEIGHT)) u_regs (
    `PRIM_HLS_REGS_CONNECT,
    .src_addr_o       (src_addr),
    .src_stride_o     (src_stride),
    .width_o          (width),
    .height_o         (height),
    .threshold_o      (threshold),
    .edge_o           (edge_arg),
    .corner_addr_o    (corner_addr),
    .corner_capacity_o (corner_capacity),
    .blur_addr_o      (blur_addr),
    .blur_stride_o    (blur_stride),
    .next_addr_o      (next_addr),
    .next_stride_o    (next_stride),
    .next_width_o     (next_width),
    .next_height_o    (next_height),
    .coef_addr_o      (coef_addr),
    .corner_count_i   (corner_count),
    .corner_count_vld_i (ap_done),
    .status_i         (status),
    .status_vld_i     (ap_done),
    .cycles_i         (cycles),
    .cycles_vld_i     (ap_done)
  );

  orb_level_core #(.MAX_WIDTH(MAX_WIDTH), .MAX_HEIGHT(MAX_HEIGHT)) u_core (
    `PRIM_HLS_CORE_CONNECT,
    .src_addr_i           (src_addr),
    .src_stride_i         (src_stride),
    .width_i              (width),
    .height_i             (height),
    .threshold_i          (threshold),
    .edge_i               (edge_arg),
    .corner_addr_i        (corner_addr),
    .corner_capacity_i    (corner_capacity),
    .blur_addr_i          (blur_addr),
    .blur_stride_i        (blur_stride),
    .next_addr_i          (next_addr),
    .next_stride_i        (next_stride),
    .next_width_i         (next_width),
    .next_height_i        (next_height),
    .coef_addr_i          (coef_addr),
    .corner_count_o       (corner_count),
    .status_o             (status),
    .cycles_o             (cycles),
    `PRIM_HLS_GMEM_CONNECT
  );

  `PRIM_HLS_GMEM_TIE_OFF

endmodule
