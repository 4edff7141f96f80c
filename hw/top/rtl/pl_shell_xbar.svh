// The GP0 crossbar of a twin PL top and the per-slot AXI4-Lite nets it fans out to (included in the top's body
// after `localparam int unsigned NumSlots` and `localparam logic [NumSlots-1:0] SlotPresent`). Slot n is the
// 64 KiB window at 0x4000_0000 + n * 0x1_0000; the slot arrays below are what each IP's control port connects to:
//   awaddr[n], awvalid[n], awready[n], wdata[n], wstrb[n], wvalid[n], wready[n], bresp[n], bvalid[n], bready[n],
//   araddr[n], arvalid[n], arready[n], rdata[n], rresp[n], rvalid[n], rready[n].
  logic [NumSlots-1:0][31:0] awaddr, wdata, araddr, rdata;
  logic [NumSlots-1:0][3:0]  wstrb;
  logic [NumSlots-1:0][1:0]  bresp, rresp;
  logic [NumSlots-1:0]       awvalid, awready, wvalid, wready, bvalid, bready;
  logic [NumSlots-1:0]       arvalid, arready, rvalid, rready;

  axil_xbar #(
    .NumSlots(NumSlots),
    .SlotPresent(SlotPresent)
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
