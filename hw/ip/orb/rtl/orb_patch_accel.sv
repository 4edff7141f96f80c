// orb_patch_accel: the ORB patch engine (Harris scores, or moments + angle bin + steered BRIEF, for a list of
// keypoints of one level) with the port list of a Vitis HLS export: ap_ctrl_hs on the AXI4-Lite "control" bundle,
// `interrupt`, and one 64-bit AXI4 master `m_axi_gmem` (INCR bursts of at most 6 beats that never cross 4 KiB, one
// ID, responses in order). Contract: docs/kernels/orb.md ("Hardware"); registers: docs/kernels/orb_patch.md
// (generated from hw/ip/orb/data/orb_patch.regs.json).
module orb_patch_accel #(
  parameter int unsigned C_S_AXI_CONTROL_ADDR_WIDTH = 7,
  parameter int unsigned C_S_AXI_CONTROL_DATA_WIDTH = 32
) (
  input  logic        ap_clk,
  input  logic        ap_rst_n,
  // AXI4-Lite control
  input  logic                                    s_axi_control_AWVALID,
  output logic                                    s_axi_control_AWREADY,
  input  logic [C_S_AXI_CONTROL_ADDR_WIDTH-1:0]   s_axi_control_AWADDR,
  input  logic                                    s_axi_control_WVALID,
  output logic                                    s_axi_control_WREADY,
  input  logic [C_S_AXI_CONTROL_DATA_WIDTH-1:0]   s_axi_control_WDATA,
  input  logic [C_S_AXI_CONTROL_DATA_WIDTH/8-1:0] s_axi_control_WSTRB,
  input  logic                                    s_axi_control_ARVALID,
  output logic                                    s_axi_control_ARREADY,
  input  logic [C_S_AXI_CONTROL_ADDR_WIDTH-1:0]   s_axi_control_ARADDR,
  output logic                                    s_axi_control_RVALID,
  input  logic                                    s_axi_control_RREADY,
  output logic [C_S_AXI_CONTROL_DATA_WIDTH-1:0]   s_axi_control_RDATA,
  output logic [1:0]                              s_axi_control_RRESP,
  output logic                                    s_axi_control_BVALID,
  input  logic                                    s_axi_control_BREADY,
  output logic [1:0]                              s_axi_control_BRESP,
  output logic                                    interrupt,
  // AXI4 master into memory
  output logic [31:0] m_axi_gmem_ARADDR,
  output logic [7:0]  m_axi_gmem_ARLEN,
  output logic [2:0]  m_axi_gmem_ARSIZE,
  output logic [1:0]  m_axi_gmem_ARBURST,
  output logic        m_axi_gmem_ARVALID,
  input  logic        m_axi_gmem_ARREADY,
  input  logic [63:0] m_axi_gmem_RDATA,
  input  logic [1:0]  m_axi_gmem_RRESP,
  input  logic        m_axi_gmem_RLAST,
  input  logic        m_axi_gmem_RVALID,
  output logic        m_axi_gmem_RREADY,
  output logic [31:0] m_axi_gmem_AWADDR,
  output logic [7:0]  m_axi_gmem_AWLEN,
  output logic [2:0]  m_axi_gmem_AWSIZE,
  output logic [1:0]  m_axi_gmem_AWBURST,
  output logic        m_axi_gmem_AWVALID,
  input  logic        m_axi_gmem_AWREADY,
  output logic [63:0] m_axi_gmem_WDATA,
  output logic [7:0]  m_axi_gmem_WSTRB,
  output logic        m_axi_gmem_WLAST,
  output logic        m_axi_gmem_WVALID,
  input  logic        m_axi_gmem_WREADY,
  input  logic [1:0]  m_axi_gmem_BRESP,
  input  logic        m_axi_gmem_BVALID,
  output logic        m_axi_gmem_BREADY
);

  // One register turns the active-low reset into the synchronous active-high reset of every block.
  logic rst_q;
  always_ff @(posedge ap_clk) rst_q <= !ap_rst_n;

  logic ap_start, ap_done, ap_idle, ap_ready;
  logic [31:0] mode, level_addr, level_stride, blur_addr, blur_stride, width, height;
  logic [31:0] kp_addr, kp_count, out_addr, status, cycles;

  orb_patch_reg_top u_regs (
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
    .clk_i          (ap_clk),
    .rst_i          (rst_q),
    .start_i        (ap_start),
    .done_o         (ap_done),
    .idle_o         (ap_idle),
    .ready_o        (ap_ready),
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
    .m_araddr_o     (m_axi_gmem_ARADDR),
    .m_arlen_o      (m_axi_gmem_ARLEN),
    .m_arvalid_o    (m_axi_gmem_ARVALID),
    .m_arready_i    (m_axi_gmem_ARREADY),
    .m_rdata_i      (m_axi_gmem_RDATA),
    .m_rresp_i      (m_axi_gmem_RRESP),
    .m_rlast_i      (m_axi_gmem_RLAST),
    .m_rvalid_i     (m_axi_gmem_RVALID),
    .m_rready_o     (m_axi_gmem_RREADY),
    .m_awaddr_o     (m_axi_gmem_AWADDR),
    .m_awlen_o      (m_axi_gmem_AWLEN),
    .m_awvalid_o    (m_axi_gmem_AWVALID),
    .m_awready_i    (m_axi_gmem_AWREADY),
    .m_wdata_o      (m_axi_gmem_WDATA),
    .m_wstrb_o      (m_axi_gmem_WSTRB),
    .m_wlast_o      (m_axi_gmem_WLAST),
    .m_wvalid_o     (m_axi_gmem_WVALID),
    .m_wready_i     (m_axi_gmem_WREADY),
    .m_bresp_i      (m_axi_gmem_BRESP),
    .m_bvalid_i     (m_axi_gmem_BVALID),
    .m_bready_o     (m_axi_gmem_BREADY)
  );

  // 8-byte beats, incrementing bursts.
  assign m_axi_gmem_ARSIZE = 3'd3;
  assign m_axi_gmem_ARBURST = 2'b01;
  assign m_axi_gmem_AWSIZE = 3'd3;
  assign m_axi_gmem_AWBURST = 2'b01;

endmodule
