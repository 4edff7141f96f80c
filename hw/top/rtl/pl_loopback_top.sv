// Twin top for testing the PL plumbing alone: the GP0 crossbar and one stream DMA in slot 1
// (0x4001_0000) whose MM2S stream feeds its own S2MM, so a buffer goes DDR -> stream -> DDR. Slot 0 is left
// empty on purpose (an access there must answer DECERR). Ports are those of pl_top: the C++ harness
// (sim/pl/) drives either.
module pl_loopback_top (
  input  logic clk_i,
  input  logic rst_ni,
  // twin-only configuration and fault injection (not board signals)
  input  logic [4:0] cfg_len_width_i,
  input  logic       fault_drop_tlast_i,

  // PS M_AXI_GP0 (AXI4-Lite subset)
  input  logic [31:0] gp0_awaddr_i,
  input  logic        gp0_awvalid_i,
  output logic        gp0_awready_o,
  input  logic [31:0] gp0_wdata_i,
  input  logic [3:0]  gp0_wstrb_i,
  input  logic        gp0_wvalid_i,
  output logic        gp0_wready_o,
  output logic [1:0]  gp0_bresp_o,
  output logic        gp0_bvalid_o,
  input  logic        gp0_bready_i,
  input  logic [31:0] gp0_araddr_i,
  input  logic        gp0_arvalid_i,
  output logic        gp0_arready_o,
  output logic [31:0] gp0_rdata_o,
  output logic [1:0]  gp0_rresp_o,
  output logic        gp0_rvalid_o,
  input  logic        gp0_rready_i,

  // PS S_AXI_HP0 (64-bit)
  output logic [31:0] hp0_araddr_o,
  output logic [7:0]  hp0_arlen_o,
  output logic        hp0_arvalid_o,
  input  logic        hp0_arready_i,
  input  logic [63:0] hp0_rdata_i,
  input  logic [1:0]  hp0_rresp_i,
  input  logic        hp0_rlast_i,
  input  logic        hp0_rvalid_i,
  output logic        hp0_rready_o,
  output logic [31:0] hp0_awaddr_o,
  output logic [7:0]  hp0_awlen_o,
  output logic        hp0_awvalid_o,
  input  logic        hp0_awready_i,
  output logic [63:0] hp0_wdata_o,
  output logic [7:0]  hp0_wstrb_o,
  output logic        hp0_wlast_o,
  output logic        hp0_wvalid_o,
  input  logic        hp0_wready_i,
  input  logic [1:0]  hp0_bresp_i,
  input  logic        hp0_bvalid_i,
  output logic        hp0_bready_o,

  // PS IRQ_F2P: bit n is the interrupt of slot n
  output logic [15:0] irq_o
);
  localparam int unsigned NumSlots = 2;

  logic [NumSlots-1:0][31:0] awaddr, wdata, araddr, rdata;
  logic [NumSlots-1:0][3:0]  wstrb;
  logic [NumSlots-1:0][1:0]  bresp, rresp;
  logic [NumSlots-1:0]       awvalid, awready, wvalid, wready, bvalid, bready;
  logic [NumSlots-1:0]       arvalid, arready, rvalid, rready;

  axil_xbar #(
    .NumSlots(NumSlots),
    .SlotPresent(2'b10)
  ) u_xbar (
    .clk_i, .rst_ni,
    .s_awaddr_i(gp0_awaddr_i), .s_awvalid_i(gp0_awvalid_i), .s_awready_o(gp0_awready_o),
    .s_wdata_i(gp0_wdata_i), .s_wstrb_i(gp0_wstrb_i), .s_wvalid_i(gp0_wvalid_i), .s_wready_o(gp0_wready_o),
    .s_bresp_o(gp0_bresp_o), .s_bvalid_o(gp0_bvalid_o), .s_bready_i(gp0_bready_i),
    .s_araddr_i(gp0_araddr_i), .s_arvalid_i(gp0_arvalid_i), .s_arready_o(gp0_arready_o),
    .s_rdata_o(gp0_rdata_o), .s_rresp_o(gp0_rresp_o), .s_rvalid_o(gp0_rvalid_o), .s_rready_i(gp0_rready_i),
    .m_awaddr_o(awaddr), .m_awvalid_o(awvalid), .m_awready_i(awready),
    .m_wdata_o(wdata), .m_wstrb_o(wstrb), .m_wvalid_o(wvalid), .m_wready_i(wready),
    .m_bresp_i(bresp), .m_bvalid_i(bvalid), .m_bready_o(bready),
    .m_araddr_o(araddr), .m_arvalid_o(arvalid), .m_arready_i(arready),
    .m_rdata_i(rdata), .m_rresp_i(rresp), .m_rvalid_i(rvalid), .m_rready_o(rready)
  );

  // slot 0 is empty: the crossbar never selects it
  assign awready[0] = 1'b0;
  assign wready[0] = 1'b0;
  assign bresp[0] = 2'b00;
  assign bvalid[0] = 1'b0;
  assign arready[0] = 1'b0;
  assign rdata[0] = '0;
  assign rresp[0] = 2'b00;
  assign rvalid[0] = 1'b0;
  logic unused_slot0;
  assign unused_slot0 = ^{awaddr[0], awvalid[0], wdata[0], wstrb[0], wvalid[0], bready[0], araddr[0],
                          arvalid[0], rready[0]};

  logic [7:0] loop_tdata;
  logic       loop_tvalid, loop_tready, loop_tlast;
  logic       mm2s_irq, s2mm_irq;

  axis_dma #(
    .Mm2sWidth(8),
    .S2mmWidth(8)
  ) u_dma (
    .clk_i, .rst_ni, .cfg_len_width_i,
    .s_awaddr_i(awaddr[1]), .s_awvalid_i(awvalid[1]), .s_awready_o(awready[1]),
    .s_wdata_i(wdata[1]), .s_wstrb_i(wstrb[1]), .s_wvalid_i(wvalid[1]), .s_wready_o(wready[1]),
    .s_bresp_o(bresp[1]), .s_bvalid_o(bvalid[1]), .s_bready_i(bready[1]),
    .s_araddr_i(araddr[1]), .s_arvalid_i(arvalid[1]), .s_arready_o(arready[1]),
    .s_rdata_o(rdata[1]), .s_rresp_o(rresp[1]), .s_rvalid_o(rvalid[1]), .s_rready_i(rready[1]),
    .m_araddr_o(hp0_araddr_o), .m_arlen_o(hp0_arlen_o), .m_arvalid_o(hp0_arvalid_o), .m_arready_i(hp0_arready_i),
    .m_rdata_i(hp0_rdata_i), .m_rresp_i(hp0_rresp_i), .m_rlast_i(hp0_rlast_i), .m_rvalid_i(hp0_rvalid_i),
    .m_rready_o(hp0_rready_o),
    .m_awaddr_o(hp0_awaddr_o), .m_awlen_o(hp0_awlen_o), .m_awvalid_o(hp0_awvalid_o), .m_awready_i(hp0_awready_i),
    .m_wdata_o(hp0_wdata_o), .m_wstrb_o(hp0_wstrb_o), .m_wlast_o(hp0_wlast_o), .m_wvalid_o(hp0_wvalid_o),
    .m_wready_i(hp0_wready_i),
    .m_bresp_i(hp0_bresp_i), .m_bvalid_i(hp0_bvalid_i), .m_bready_o(hp0_bready_o),
    .mm2s_tdata_o(loop_tdata), .mm2s_tvalid_o(loop_tvalid), .mm2s_tready_i(loop_tready), .mm2s_tlast_o(loop_tlast),
    .s2mm_tdata_i(loop_tdata), .s2mm_tvalid_i(loop_tvalid), .s2mm_tready_o(loop_tready),
    .s2mm_tlast_i(loop_tlast && !fault_drop_tlast_i),
    .mm2s_introut_o(mm2s_irq), .s2mm_introut_o(s2mm_irq)
  );

  assign irq_o = {14'd0, mm2s_irq || s2mm_irq, 1'b0};
endmodule
