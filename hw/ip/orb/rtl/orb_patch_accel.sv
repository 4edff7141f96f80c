// orb_patch_accel: the ORB patch engine (Harris scores, or moments + angle bin + steered BRIEF, for a list of
// keypoints of one level) with the port list of a Vitis HLS export: ap_ctrl_hs on the AXI4-Lite "control" bundle,
// `interrupt`, and one 64-bit AXI4 master `m_axi_gmem` (INCR bursts of at most 6 beats that never cross 4 KiB, one
// ID, responses in order). Contract: docs/kernels/orb.md ("Hardware"); registers: docs/kernels/orb_patch.md
// (generated from hw/ip/orb/data/orb_patch.regs.json).
`include "prim_axi_ports.svh"

module orb_patch_accel #(
  parameter int unsigned C_S_AXI_CONTROL_ADDR_WIDTH = orb_patch_reg_pkg::AddressBits,
  parameter int unsigned C_S_AXI_CONTROL_DATA_WIDTH = 32
) (
  `PRIM_HLS_CTRL_PORTS,
  `PRIM_HLS_GMEM_PORTS
);

  `PRIM_HLS_AP_SIGNALS
  logic [31:0] mode, level_addr, level_stride, blur_addr, blur_stride, width, height;
  logic [31:0] kp_addr, kp_count, out_addr, status, cycles;

  orb_patch_reg_top u_regs (
    `PRIM_HLS_REGS_CONNECT,
    .mode_o          (mode),
    .level_addr_o    (level_addr),
    .level_stride_o  (level_stride),
    .blur_addr_o     (blur_addr),
    .blur_stride_o   (blur_stride),
    .width_o         (width),
    .height_o        (height),
    .kp_addr_o       (kp_addr),
    .kp_count_o      (kp_count),
    .out_addr_o      (out_addr),
    .status_i        (status),
    .status_vld_i    (ap_done),
    .cycles_i        (cycles),
    .cycles_vld_i    (ap_done)
  );

  orb_patch_core u_core (
    `PRIM_HLS_CORE_CONNECT,
    .mode_i         (mode),
    .level_addr_i   (level_addr),
    .level_stride_i (level_stride),
    .blur_addr_i    (blur_addr),
    .blur_stride_i  (blur_stride),
    .width_i        (width),
    .height_i       (height),
    .kp_addr_i      (kp_addr),
    .kp_count_i     (kp_count),
    .out_addr_i     (out_addr),
    .status_o       (status),
    .cycles_o       (cycles),
    `PRIM_HLS_GMEM_CONNECT
  );

  `PRIM_HLS_GMEM_TIE_OFF

endmodule
