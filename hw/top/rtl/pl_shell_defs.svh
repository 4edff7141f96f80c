// Connection macros of the twin PL tops (hw/top/rtl/pl_*_top.sv), so each top lists only what differs.
//   PL_SHELL_SLOT(n): the lowRISC-style AXI4-Lite slave port (s_*) of one of our blocks (axis_dma,
//                     axis_video_framer) on crossbar slot n (nets of pl_shell_xbar.svh).
//   PL_SHELL_HP0:     an AXI master port (m_*) of axis_dma straight onto S_AXI_HP0 (pl_shell_ports.svh).
`ifndef PL_SHELL_DEFS_SVH
`define PL_SHELL_DEFS_SVH

`define PL_SHELL_SLOT(n) \
    .s_awaddr_i(awaddr[n]), .s_awvalid_i(awvalid[n]), .s_awready_o(awready[n]), \
    .s_wdata_i(wdata[n]), .s_wstrb_i(wstrb[n]), .s_wvalid_i(wvalid[n]), .s_wready_o(wready[n]), \
    .s_bresp_o(bresp[n]), .s_bvalid_o(bvalid[n]), .s_bready_i(bready[n]), \
    .s_araddr_i(araddr[n]), .s_arvalid_i(arvalid[n]), .s_arready_o(arready[n]), \
    .s_rdata_o(rdata[n]), .s_rresp_o(rresp[n]), .s_rvalid_o(rvalid[n]), .s_rready_i(rready[n])

`define PL_SHELL_HP0 \
    .m_araddr_o(hp0_araddr_o), .m_arlen_o(hp0_arlen_o), .m_arvalid_o(hp0_arvalid_o), .m_arready_i(hp0_arready_i), \
    .m_rdata_i(hp0_rdata_i), .m_rresp_i(hp0_rresp_i), .m_rlast_i(hp0_rlast_i), .m_rvalid_i(hp0_rvalid_i), \
    .m_rready_o(hp0_rready_o), \
    .m_awaddr_o(hp0_awaddr_o), .m_awlen_o(hp0_awlen_o), .m_awvalid_o(hp0_awvalid_o), .m_awready_i(hp0_awready_i), \
    .m_wdata_o(hp0_wdata_o), .m_wstrb_o(hp0_wstrb_o), .m_wlast_o(hp0_wlast_o), .m_wvalid_o(hp0_wvalid_o), \
    .m_wready_i(hp0_wready_i), \
    .m_bresp_i(hp0_bresp_i), .m_bvalid_i(hp0_bvalid_i), .m_bready_o(hp0_bready_o)

// The HLS-style control port (s_axi_control_*, 7-bit byte address) of an accelerator on crossbar slot n.
`define PL_SHELL_HLS_CONTROL(n) \
    .s_axi_control_AWVALID(awvalid[n]), .s_axi_control_AWREADY(awready[n]), \
    .s_axi_control_AWADDR(awaddr[n][6:0]), \
    .s_axi_control_WVALID(wvalid[n]), .s_axi_control_WREADY(wready[n]), .s_axi_control_WDATA(wdata[n]), \
    .s_axi_control_WSTRB(wstrb[n]), \
    .s_axi_control_ARVALID(arvalid[n]), .s_axi_control_ARREADY(arready[n]), \
    .s_axi_control_ARADDR(araddr[n][6:0]), \
    .s_axi_control_RVALID(rvalid[n]), .s_axi_control_RREADY(rready[n]), .s_axi_control_RDATA(rdata[n]), \
    .s_axi_control_RRESP(rresp[n]), \
    .s_axi_control_BVALID(bvalid[n]), .s_axi_control_BREADY(bready[n]), .s_axi_control_BRESP(bresp[n])

`endif
