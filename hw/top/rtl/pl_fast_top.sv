// Twin top with the FAST accelerator, as the board design connects it:
//   slot 0 0x4000_0000 fast_accel  (AXI4-Lite control, IRQ_F2P[0])
//   slot 1 0x4001_0000 fast_dma    (PG021-style DMA: MM2S pixels from DDR, S2MM corner records to DDR; IRQ_F2P[1])
//   slot 2 0x4002_0000 fast_framer (TUSER/TLAST video framing of the MM2S stream)
// DDR through S_AXI_HP0 (the DMA's master). Ports and crossbar from the shared shell (pl_shell_*.svh), so one C++
// harness drives every top.
`include "pl_shell_defs.svh"

module pl_fast_top #(
  parameter int unsigned MaxWidth = fast_reg_pkg::MaxWidthDefault
) (
`include "pl_shell_ports.svh"
);
  localparam int unsigned NumSlots = 3;
  localparam logic [NumSlots-1:0] SlotPresent = 3'b111;
`include "pl_shell_xbar.svh"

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
    `PL_SHELL_HLS_CONTROL(0),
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
    `PL_SHELL_SLOT(1),
    `PL_SHELL_HP0,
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
    `PL_SHELL_SLOT(2),
    .in_tdata_i(mm2s_tdata), .in_tvalid_i(mm2s_tvalid), .in_tready_o(mm2s_tready), .in_tlast_i(mm2s_tlast),
    .out_tdata_o(pix_tdata), .out_tvalid_o(pix_tvalid), .out_tready_i(pix_tready), .out_tuser_o(pix_tuser),
    .out_tlast_o(pix_tlast)
  );

  // IRQ_F2P[0] = fast_accel done, [1] = fast_dma (S2MM completion / any DMA error)
  assign irq_o = {14'd0, mm2s_irq || s2mm_irq, fast_irq};
endmodule
