// fast_accel: FAST-9/16 corners with 3x3 NMS, with the port list of a Vitis HLS export of hls/fast/fast_accel.cc
// (ap_ctrl_hs on the AXI4-Lite "control" bundle, AXI4-Stream src and corners), so the same driver and harness
// work with this RTL and with a vendor export. Registers: docs/kernels/fast.md (generated from
// hw/ip/fast/data/fast.regs.json).
`include "prim_axi_ports.svh"

module fast_accel #(
  parameter int unsigned MAX_WIDTH = fast_reg_pkg::MaxWidthDefault,
  parameter int unsigned C_S_AXI_CONTROL_ADDR_WIDTH = fast_reg_pkg::AddressBits,
  parameter int unsigned C_S_AXI_CONTROL_DATA_WIDTH = 32
) (
  `PRIM_HLS_CTRL_PORTS,
  // AXI4-Stream pixels (TUSER = start of frame, TLAST = end of line)
  input  logic [7:0]  src_TDATA,
  input  logic        src_TVALID,
  output logic        src_TREADY,
  input  logic [0:0]  src_TKEEP,
  input  logic [0:0]  src_TSTRB,
  input  logic [0:0]  src_TUSER,
  input  logic [0:0]  src_TLAST,
  // AXI4-Stream corner records x[11:0] y[23:12] score[31:24], terminator 0x00FFFFFF with TLAST
  output logic [31:0] corners_TDATA,
  output logic        corners_TVALID,
  input  logic        corners_TREADY,
  output logic [3:0]  corners_TKEEP,
  output logic [3:0]  corners_TSTRB,
  output logic [0:0]  corners_TUSER,
  output logic [0:0]  corners_TLAST
);

  `PRIM_HLS_AP_SIGNALS
  logic [31:0] width, height, threshold, corner_count, status;

  fast_reg_top #(.MAX_WIDTH(MAX_WIDTH)) u_regs (
    `PRIM_HLS_REGS_CONNECT,
    .width_o         (width),
    .height_o        (height),
    .threshold_o     (threshold),
    .corner_count_i  (corner_count),
    .corner_count_vld_i (ap_done),
    .status_i        (status),
    .status_vld_i    (ap_done)
  );

  fast_core #(.MAX_WIDTH(MAX_WIDTH)) u_core (
    `PRIM_HLS_CORE_CONNECT,
    .width_i          (width),
    .height_i         (height),
    .threshold_i      (threshold),
    .corner_count_o   (corner_count),
    .status_o         (status),
    .src_tdata_i      (src_TDATA),
    .src_tvalid_i     (src_TVALID),
    .src_tready_o     (src_TREADY),
    .src_tuser_i      (src_TUSER[0]),
    .src_tlast_i      (src_TLAST[0]),
    .corners_tdata_o  (corners_TDATA),
    .corners_tvalid_o (corners_TVALID),
    .corners_tready_i (corners_TREADY),
    .corners_tlast_o  (corners_TLAST[0])
  );

  assign corners_TKEEP = 4'hF;
  assign corners_TSTRB = 4'hF;
  assign corners_TUSER = 1'b0;

  // Byte qualifiers of a one-byte stream carry no information.
  logic unused_src_qualifiers;
  assign unused_src_qualifiers = ^{src_TKEEP, src_TSTRB};

endmodule
