// fast_accel: FAST-9/16 corners with 3x3 NMS, with the port list of a Vitis HLS export of hls/fast/fast_accel.cc
// (ap_ctrl_hs on the AXI4-Lite "control" bundle, AXI4-Stream src and corners), so the same driver and harness
// work with this RTL and with a vendor export. Registers: docs/kernels/fast.md (generated from
// hw/ip/fast/data/fast.regs.json).
module fast_accel #(
  parameter int unsigned MAX_WIDTH = 2048,
  parameter int unsigned C_S_AXI_CONTROL_ADDR_WIDTH = 7,
  parameter int unsigned C_S_AXI_CONTROL_DATA_WIDTH = 32
) (
  input  logic        ap_clk,
  input  logic        ap_rst_n,
  // AXI4-Lite control
  input  logic                                  s_axi_control_AWVALID,
  output logic                                  s_axi_control_AWREADY,
  input  logic [C_S_AXI_CONTROL_ADDR_WIDTH-1:0] s_axi_control_AWADDR,
  input  logic                                  s_axi_control_WVALID,
  output logic                                  s_axi_control_WREADY,
  input  logic [C_S_AXI_CONTROL_DATA_WIDTH-1:0] s_axi_control_WDATA,
  input  logic [C_S_AXI_CONTROL_DATA_WIDTH/8-1:0] s_axi_control_WSTRB,
  input  logic                                  s_axi_control_ARVALID,
  output logic                                  s_axi_control_ARREADY,
  input  logic [C_S_AXI_CONTROL_ADDR_WIDTH-1:0] s_axi_control_ARADDR,
  output logic                                  s_axi_control_RVALID,
  input  logic                                  s_axi_control_RREADY,
  output logic [C_S_AXI_CONTROL_DATA_WIDTH-1:0] s_axi_control_RDATA,
  output logic [1:0]                            s_axi_control_RRESP,
  output logic                                  s_axi_control_BVALID,
  input  logic                                  s_axi_control_BREADY,
  output logic [1:0]                            s_axi_control_BRESP,
  output logic                                  interrupt,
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

  // One register turns the active-low reset into the synchronous active-high reset of every block (so synthesis
  // does not invert it per flip-flop).
  logic rst_q;
  always_ff @(posedge ap_clk) rst_q <= !ap_rst_n;

  logic ap_start, ap_done, ap_idle, ap_ready;
  logic [31:0] width, height, threshold, corner_count, status;

  fast_reg_top #(.MAX_WIDTH(MAX_WIDTH)) u_regs (
    .clk_i           (ap_clk),
    .rst_i           (rst_q),
    .s_axi_awvalid_i (s_axi_control_AWVALID),
    .s_axi_awready_o (s_axi_control_AWREADY),
    .s_axi_awaddr_i  (s_axi_control_AWADDR),
    .s_axi_wvalid_i  (s_axi_control_WVALID),
    .s_axi_wready_o  (s_axi_control_WREADY),
    .s_axi_wdata_i   (s_axi_control_WDATA),
    .s_axi_wstrb_i   (s_axi_control_WSTRB),
    .s_axi_bvalid_o  (s_axi_control_BVALID),
    .s_axi_bready_i  (s_axi_control_BREADY),
    .s_axi_bresp_o   (s_axi_control_BRESP),
    .s_axi_arvalid_i (s_axi_control_ARVALID),
    .s_axi_arready_o (s_axi_control_ARREADY),
    .s_axi_araddr_i  (s_axi_control_ARADDR),
    .s_axi_rvalid_o  (s_axi_control_RVALID),
    .s_axi_rready_i  (s_axi_control_RREADY),
    .s_axi_rdata_o   (s_axi_control_RDATA),
    .s_axi_rresp_o   (s_axi_control_RRESP),
    .ap_start_o      (ap_start),
    .ap_done_i       (ap_done),
    .ap_idle_i       (ap_idle),
    .ap_ready_i      (ap_ready),
    .interrupt_o     (interrupt),
    .width_o         (width),
    .height_o        (height),
    .threshold_o     (threshold),
    .corner_count_i  (corner_count),
    .corner_count_vld_i (ap_done),
    .status_i        (status),
    .status_vld_i    (ap_done)
  );

  fast_core #(.MAX_WIDTH(MAX_WIDTH)) u_core (
    .clk_i            (ap_clk),
    .rst_i            (rst_q),
    .start_i          (ap_start),
    .done_o           (ap_done),
    .idle_o           (ap_idle),
    .ready_o          (ap_ready),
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
