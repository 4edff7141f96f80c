// orb_level_accel: the streaming level pass of the ORB accelerator (FAST-9 + NMS corners inside the edge, the 7x7
// blur, the INTER_LINEAR_EXACT resize to the next level), with the port list of a Vitis HLS export: ap_ctrl_hs on
// the AXI4-Lite "control" bundle and one 64-bit AXI4 master m_axi_gmem (INCR bursts of 1..16 beats, never across
// 4 KiB; only the signals a Zynq HP port needs, the rest are constants). Registers: docs/kernels/orb_level.md
// (generated from hw/ip/orb/data/orb_level.regs.json); behaviour: docs/kernels/orb.md, "Hardware".
module orb_level_accel #(
  parameter int unsigned MAX_WIDTH  = 2048,
  parameter int unsigned MAX_HEIGHT = 2048,
  parameter int unsigned C_S_AXI_CONTROL_ADDR_WIDTH = 8,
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
  // AXI4 master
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
  logic [31:0] src_addr, src_stride, width, height, threshold, edge_arg, corner_addr, corner_capacity, blur_addr, blur_stride, next_addr, next_stride, next_width, next_height, coef_addr, corner_count, status, cycles;

  orb_level_reg_top #(.MAX_WIDTH(MAX_WIDTH), .MAX_HEIGHT(MAX_HEIGHT)) u_regs (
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
    .clk_i    (ap_clk),
    .rst_i    (rst_q),
    .start_i  (ap_start),
    .done_o   (ap_done),
    .idle_o   (ap_idle),
    .ready_o  (ap_ready),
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
    .araddr_o  (m_axi_gmem_ARADDR),
    .arlen_o   (m_axi_gmem_ARLEN),
    .arvalid_o (m_axi_gmem_ARVALID),
    .arready_i (m_axi_gmem_ARREADY),
    .rdata_i   (m_axi_gmem_RDATA),
    .rresp_i   (m_axi_gmem_RRESP),
    .rvalid_i  (m_axi_gmem_RVALID),
    .rready_o  (m_axi_gmem_RREADY),
    .awaddr_o  (m_axi_gmem_AWADDR),
    .awlen_o   (m_axi_gmem_AWLEN),
    .awvalid_o (m_axi_gmem_AWVALID),
    .awready_i (m_axi_gmem_AWREADY),
    .wdata_o   (m_axi_gmem_WDATA),
    .wstrb_o   (m_axi_gmem_WSTRB),
    .wlast_o   (m_axi_gmem_WLAST),
    .wvalid_o  (m_axi_gmem_WVALID),
    .wready_i  (m_axi_gmem_WREADY),
    .bresp_i   (m_axi_gmem_BRESP),
    .bvalid_i  (m_axi_gmem_BVALID),
    .bready_o  (m_axi_gmem_BREADY)
  );

  // 64-bit beats, INCR bursts.
  assign m_axi_gmem_ARSIZE  = 3'd3;
  assign m_axi_gmem_ARBURST = 2'b01;
  assign m_axi_gmem_AWSIZE  = 3'd3;
  assign m_axi_gmem_AWBURST = 2'b01;

  // The burst length tells where a read burst ends; RLAST adds nothing.
  logic unused_rlast;
  assign unused_rlast = m_axi_gmem_RLAST;

endmodule
