// Twin top with the FAST accelerator, as the board design connects it:
//   slot 0 0x4000_0000 fast_accel  (AXI4-Lite control, IRQ_F2P[0])
//   slot 1 0x4001_0000 fast_dma    (PG021-style DMA: MM2S pixels from DDR, S2MM corner records to DDR; IRQ_F2P[1])
//   slot 2 0x4002_0000 fast_framer (TUSER/TLAST video framing of the MM2S stream)
// DDR through S_AXI_HP0 (the DMA's master). Ports as pl_loopback_top, so one C++ harness drives both.
module pl_fast_top #(
  parameter int unsigned MaxWidth = 2048
) (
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
  localparam int unsigned NumSlots = 3;

  logic [NumSlots-1:0][31:0] awaddr, wdata, araddr, rdata;
  logic [NumSlots-1:0][3:0]  wstrb;
  logic [NumSlots-1:0][1:0]  bresp, rresp;
  logic [NumSlots-1:0]       awvalid, awready, wvalid, wready, bvalid, bready;
  logic [NumSlots-1:0]       arvalid, arready, rvalid, rready;

  axil_xbar #(
    .NumSlots(NumSlots),
    .SlotPresent(3'b111)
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

  // ---- slot 0: fast_accel (0x4000_0000) ----
  logic [7:0]  pix_tdata;
  logic        pix_tvalid, pix_tready, pix_tuser, pix_tlast;
  logic [31:0] rec_tdata;
  logic        rec_tvalid, rec_tready;
  logic [0:0]  rec_tlast, rec_tuser;
  logic [3:0]  rec_tkeep, rec_tstrb;
  logic        fast_irq;

  fast_accel #(
    .MAX_WIDTH(MaxWidth)
  ) u_fast (
    .ap_clk(clk_i),
    .ap_rst_n(rst_ni),
    .s_axi_control_AWVALID(awvalid[0]), .s_axi_control_AWREADY(awready[0]), .s_axi_control_AWADDR(awaddr[0][6:0]),
    .s_axi_control_WVALID(wvalid[0]), .s_axi_control_WREADY(wready[0]), .s_axi_control_WDATA(wdata[0]),
    .s_axi_control_WSTRB(wstrb[0]),
    .s_axi_control_ARVALID(arvalid[0]), .s_axi_control_ARREADY(arready[0]), .s_axi_control_ARADDR(araddr[0][6:0]),
    .s_axi_control_RVALID(rvalid[0]), .s_axi_control_RREADY(rready[0]), .s_axi_control_RDATA(rdata[0]),
    .s_axi_control_RRESP(rresp[0]),
    .s_axi_control_BVALID(bvalid[0]), .s_axi_control_BREADY(bready[0]), .s_axi_control_BRESP(bresp[0]),
    .interrupt(fast_irq),
    .src_TDATA(pix_tdata), .src_TVALID(pix_tvalid), .src_TREADY(pix_tready), .src_TKEEP(1'b1), .src_TSTRB(1'b1),
    .src_TUSER(pix_tuser), .src_TLAST(pix_tlast),
    .corners_TDATA(rec_tdata), .corners_TVALID(rec_tvalid), .corners_TREADY(rec_tready),
    .corners_TKEEP(rec_tkeep), .corners_TSTRB(rec_tstrb), .corners_TUSER(rec_tuser), .corners_TLAST(rec_tlast)
  );
  // the records are whole 32-bit words; the DMA ignores keep/strb/user like PG021 without TKEEP support
  logic unused_rec;
  assign unused_rec = ^{rec_tkeep, rec_tstrb, rec_tuser, awaddr[0][31:7], araddr[0][31:7]};

  // ---- slot 1: fast_dma (0x4001_0000) ----
  logic [7:0] mm2s_tdata;
  logic       mm2s_tvalid, mm2s_tready, mm2s_tlast;
  logic       mm2s_irq, s2mm_irq;

  axis_dma #(
    .Mm2sWidth(8),
    .S2mmWidth(32)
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
    .mm2s_tdata_o(mm2s_tdata), .mm2s_tvalid_o(mm2s_tvalid), .mm2s_tready_i(mm2s_tready), .mm2s_tlast_o(mm2s_tlast),
    .s2mm_tdata_i(rec_tdata), .s2mm_tvalid_i(rec_tvalid), .s2mm_tready_o(rec_tready),
    .s2mm_tlast_i(rec_tlast[0] && !fault_drop_tlast_i),
    .mm2s_introut_o(mm2s_irq), .s2mm_introut_o(s2mm_irq)
  );

  // ---- slot 2: fast_framer (0x4002_0000) ----
  axis_video_framer #(
    .DataWidth(8)
  ) u_framer (
    .clk_i, .rst_ni,
    .s_awaddr_i(awaddr[2]), .s_awvalid_i(awvalid[2]), .s_awready_o(awready[2]),
    .s_wdata_i(wdata[2]), .s_wstrb_i(wstrb[2]), .s_wvalid_i(wvalid[2]), .s_wready_o(wready[2]),
    .s_bresp_o(bresp[2]), .s_bvalid_o(bvalid[2]), .s_bready_i(bready[2]),
    .s_araddr_i(araddr[2]), .s_arvalid_i(arvalid[2]), .s_arready_o(arready[2]),
    .s_rdata_o(rdata[2]), .s_rresp_o(rresp[2]), .s_rvalid_o(rvalid[2]), .s_rready_i(rready[2]),
    .in_tdata_i(mm2s_tdata), .in_tvalid_i(mm2s_tvalid), .in_tready_o(mm2s_tready), .in_tlast_i(mm2s_tlast),
    .out_tdata_o(pix_tdata), .out_tvalid_o(pix_tvalid), .out_tready_i(pix_tready), .out_tuser_o(pix_tuser),
    .out_tlast_o(pix_tlast)
  );

  // IRQ_F2P[0] = fast_accel done, [1] = fast_dma (S2MM completion / any DMA error)
  assign irq_o = {14'd0, mm2s_irq || s2mm_irq, fast_irq};
endmodule
