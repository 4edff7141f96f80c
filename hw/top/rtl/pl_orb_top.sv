// Twin top with the ORB accelerator, as the board design connects it:
//   slot 0 0x4000_0000 orb_level_accel (streaming level pass; AXI4-Lite control, IRQ_F2P[0])
//   slot 1 0x4001_0000 orb_patch_accel (patch engine; IRQ_F2P[1])
// Both IPs are AXI4 masters of their own; axi_hp_arbiter puts them on S_AXI_HP0, so the level pass of level k+1
// and the patch work of level k share the port's bandwidth as they would on the board.
// Without the orb_patch RTL in the build (PL_ORB_HAS_PATCH undefined) slot 1 is absent: the crossbar answers it
// with DECERR and the arbiter's second master is idle.
`include "pl_shell_defs.svh"

module pl_orb_top #(
  parameter int unsigned MAX_WIDTH  = orb_level_reg_pkg::MaxWidthDefault,
  parameter int unsigned MAX_HEIGHT = orb_level_reg_pkg::MaxHeightDefault
) (
`include "pl_shell_ports.svh"
);
  localparam int unsigned NumSlots = 2;
`ifdef PL_ORB_HAS_PATCH
  localparam logic [NumSlots-1:0] SlotPresent = 2'b11;
`else
  localparam logic [NumSlots-1:0] SlotPresent = 2'b01;
`endif
`include "pl_shell_xbar.svh"

  // Per-master AXI4 nets into the arbiter: [0] orb_level, [1] orb_patch.
  logic [1:0][31:0] m_araddr, m_awaddr;
  logic [1:0][7:0]  m_arlen, m_awlen, m_wstrb;
  logic [1:0][63:0] m_wdata;
  logic [1:0]       m_arvalid, m_arready, m_rvalid, m_rready, m_awvalid, m_awready;
  logic [1:0]       m_wlast, m_wvalid, m_wready, m_bvalid, m_bready;
  logic [63:0]      m_rdata;
  logic [1:0]       m_rresp, m_bresp;
  logic             m_rlast;
  logic [1:0][2:0]  m_arsize, m_awsize;
  logic [1:0][1:0]  m_arburst, m_awburst;
  logic             level_irq, patch_irq;

  // ---- slot 0: orb_level_accel (0x4000_0000); its register map needs 8 address bits ----
  orb_level_accel #(
    .MAX_WIDTH(MAX_WIDTH),
    .MAX_HEIGHT(MAX_HEIGHT)
  ) u_level (
    .ap_clk(clk_i),
    .ap_rst_n(rst_ni),
    .s_axi_control_AWVALID(awvalid[0]), .s_axi_control_AWREADY(awready[0]), .s_axi_control_AWADDR(awaddr[0][7:0]),
    .s_axi_control_WVALID(wvalid[0]), .s_axi_control_WREADY(wready[0]), .s_axi_control_WDATA(wdata[0]),
    .s_axi_control_WSTRB(wstrb[0]),
    .s_axi_control_ARVALID(arvalid[0]), .s_axi_control_ARREADY(arready[0]), .s_axi_control_ARADDR(araddr[0][7:0]),
    .s_axi_control_RVALID(rvalid[0]), .s_axi_control_RREADY(rready[0]), .s_axi_control_RDATA(rdata[0]),
    .s_axi_control_RRESP(rresp[0]),
    .s_axi_control_BVALID(bvalid[0]), .s_axi_control_BREADY(bready[0]), .s_axi_control_BRESP(bresp[0]),
    .interrupt(level_irq),
    .m_axi_gmem_ARADDR(m_araddr[0]), .m_axi_gmem_ARLEN(m_arlen[0]), .m_axi_gmem_ARSIZE(m_arsize[0]),
    .m_axi_gmem_ARBURST(m_arburst[0]), .m_axi_gmem_ARVALID(m_arvalid[0]), .m_axi_gmem_ARREADY(m_arready[0]),
    .m_axi_gmem_RDATA(m_rdata), .m_axi_gmem_RRESP(m_rresp), .m_axi_gmem_RLAST(m_rlast),
    .m_axi_gmem_RVALID(m_rvalid[0]), .m_axi_gmem_RREADY(m_rready[0]),
    .m_axi_gmem_AWADDR(m_awaddr[0]), .m_axi_gmem_AWLEN(m_awlen[0]), .m_axi_gmem_AWSIZE(m_awsize[0]),
    .m_axi_gmem_AWBURST(m_awburst[0]), .m_axi_gmem_AWVALID(m_awvalid[0]), .m_axi_gmem_AWREADY(m_awready[0]),
    .m_axi_gmem_WDATA(m_wdata[0]), .m_axi_gmem_WSTRB(m_wstrb[0]), .m_axi_gmem_WLAST(m_wlast[0]),
    .m_axi_gmem_WVALID(m_wvalid[0]), .m_axi_gmem_WREADY(m_wready[0]),
    .m_axi_gmem_BRESP(m_bresp), .m_axi_gmem_BVALID(m_bvalid[0]), .m_axi_gmem_BREADY(m_bready[0])
  );

  // ---- slot 1: orb_patch_accel (0x4001_0000) ----
`ifdef PL_ORB_HAS_PATCH
  orb_patch_accel u_patch (
    .ap_clk(clk_i),
    .ap_rst_n(rst_ni),
    `PL_SHELL_HLS_CONTROL(1),
    .interrupt(patch_irq),
    .m_axi_gmem_ARADDR(m_araddr[1]), .m_axi_gmem_ARLEN(m_arlen[1]), .m_axi_gmem_ARSIZE(m_arsize[1]),
    .m_axi_gmem_ARBURST(m_arburst[1]), .m_axi_gmem_ARVALID(m_arvalid[1]), .m_axi_gmem_ARREADY(m_arready[1]),
    .m_axi_gmem_RDATA(m_rdata), .m_axi_gmem_RRESP(m_rresp), .m_axi_gmem_RLAST(m_rlast),
    .m_axi_gmem_RVALID(m_rvalid[1]), .m_axi_gmem_RREADY(m_rready[1]),
    .m_axi_gmem_AWADDR(m_awaddr[1]), .m_axi_gmem_AWLEN(m_awlen[1]), .m_axi_gmem_AWSIZE(m_awsize[1]),
    .m_axi_gmem_AWBURST(m_awburst[1]), .m_axi_gmem_AWVALID(m_awvalid[1]), .m_axi_gmem_AWREADY(m_awready[1]),
    .m_axi_gmem_WDATA(m_wdata[1]), .m_axi_gmem_WSTRB(m_wstrb[1]), .m_axi_gmem_WLAST(m_wlast[1]),
    .m_axi_gmem_WVALID(m_wvalid[1]), .m_axi_gmem_WREADY(m_wready[1]),
    .m_axi_gmem_BRESP(m_bresp), .m_axi_gmem_BVALID(m_bvalid[1]), .m_axi_gmem_BREADY(m_bready[1])
  );
  logic unused_patch_addr;
  assign unused_patch_addr = ^{awaddr[1][31:7], araddr[1][31:7]};
`else
  assign patch_irq    = 1'b0;
  assign m_araddr[1]  = '0;
  assign m_arlen[1]   = '0;
  assign m_arsize[1]  = 3'd3;
  assign m_arburst[1] = 2'b01;
  assign m_arvalid[1] = 1'b0;
  assign m_rready[1]  = 1'b1;
  assign m_awaddr[1]  = '0;
  assign m_awlen[1]   = '0;
  assign m_awsize[1]  = 3'd3;
  assign m_awburst[1] = 2'b01;
  assign m_awvalid[1] = 1'b0;
  assign m_wdata[1]   = '0;
  assign m_wstrb[1]   = '0;
  assign m_wlast[1]   = 1'b0;
  assign m_wvalid[1]  = 1'b0;
  assign m_bready[1]  = 1'b1;
  // The absent slot's nets: the crossbar never drives them (SlotPresent[1] = 0).
  assign awready[1] = 1'b0;
  assign wready[1]  = 1'b0;
  assign bvalid[1]  = 1'b0;
  assign bresp[1]   = 2'b00;
  assign arready[1] = 1'b0;
  assign rvalid[1]  = 1'b0;
  assign rdata[1]   = '0;
  assign rresp[1]   = 2'b00;
  logic unused_slot1;
  assign unused_slot1 = ^{awaddr[1], awvalid[1], wdata[1], wstrb[1], wvalid[1], bready[1], araddr[1],
                          arvalid[1], rready[1], m_arready[1], m_rvalid[1], m_awready[1], m_wready[1],
                          m_bvalid[1]};
`endif
  logic unused_ctrl_addr, unused_axi_consts;
  assign unused_ctrl_addr  = ^{awaddr[0][31:8], araddr[0][31:8]};
  // The HP port is 64-bit INCR only; SIZE and BURST are constants of both IPs.
  assign unused_axi_consts = ^{m_arsize, m_arburst, m_awsize, m_awburst};

  // ---- both masters onto S_AXI_HP0 ----
  axi_hp_arbiter #(.N(2), .ReadPriority0(1'b1), .ReadCapOthers(4)) u_hp0 (
    .clk_i, .rst_ni,
    .s_araddr_i(m_araddr), .s_arlen_i(m_arlen), .s_arvalid_i(m_arvalid), .s_arready_o(m_arready),
    .s_rdata_o(m_rdata), .s_rresp_o(m_rresp), .s_rlast_o(m_rlast), .s_rvalid_o(m_rvalid), .s_rready_i(m_rready),
    .s_awaddr_i(m_awaddr), .s_awlen_i(m_awlen), .s_awvalid_i(m_awvalid), .s_awready_o(m_awready),
    .s_wdata_i(m_wdata), .s_wstrb_i(m_wstrb), .s_wlast_i(m_wlast), .s_wvalid_i(m_wvalid), .s_wready_o(m_wready),
    .s_bresp_o(m_bresp), .s_bvalid_o(m_bvalid), .s_bready_i(m_bready),
    `PL_SHELL_HP0
  );

  // Stream-DMA-only shell inputs: no DMA in this top.
  logic unused_shell;
  assign unused_shell = ^{cfg_len_width_i, fault_drop_tlast_i};

  // IRQ_F2P[0] = orb_level done, [1] = orb_patch done
  assign irq_o = {14'd0, patch_irq, level_irq};
endmodule
