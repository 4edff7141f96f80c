// Twin top with the matcher, as the board design connects it:
//   slot 0 0x4000_0000 match_accel (AXI4-Lite control, IRQ_F2P[0])
//   slot 1 0x4001_0000 match_dma   (PG021-style DMA, 64-bit both ways: MM2S train + query rows from DDR into
//                                   `src`, S2MM `knn` result beats to DDR; IRQ_F2P[1])
// The DMA's MM2S TLAST (end of the buffer) is the IP's end-of-queries mark, and the IP's TLAST on the run's
// last result beat completes the S2MM transfer. DDR through S_AXI_HP0.
`include "pl_shell_defs.svh"

module pl_match_top #(
  parameter int unsigned LANES       = match_reg_pkg::LanesDefault,  // the twin build passes its own values
  parameter int unsigned TRAIN_WORDS = match_reg_pkg::TrainWordsDefault,
  parameter int unsigned L2_LANES    = match_reg_pkg::L2LanesDefault
) (
`include "pl_shell_ports.svh"
);
  localparam int unsigned NumSlots = 2;
  localparam logic [NumSlots-1:0] SlotPresent = 2'b11;
`include "pl_shell_xbar.svh"

  // ---- slot 0: match_accel (0x4000_0000) ----
  logic [63:0] src_tdata, knn_tdata;
  logic        src_tvalid, src_tready, src_tlast;
  logic        knn_tvalid, knn_tready, knn_tlast;
  logic [0:0]  knn_tuser;
  logic        match_irq;

  match_accel #(
    .LANES(LANES),
    .TRAIN_WORDS(TRAIN_WORDS),
    .L2_LANES(L2_LANES)
  ) u_match (
    .ap_clk(clk_i),
    .ap_rst_n(rst_ni),
    `PL_SHELL_HLS_CONTROL(0),
    .interrupt(match_irq),
    .src_TDATA(src_tdata), .src_TVALID(src_tvalid), .src_TREADY(src_tready), .src_TLAST(src_tlast),
    .src_TUSER(1'b0),
    .knn_TDATA(knn_tdata), .knn_TVALID(knn_tvalid), .knn_TREADY(knn_tready), .knn_TLAST(knn_tlast),
    .knn_TUSER(knn_tuser)
  );
  // rank-0 marks are for stream consumers that split queries; the DMA writes whole beats
  logic unused_match;
  assign unused_match = ^{knn_tuser, awaddr[0][31:7], araddr[0][31:7]};

  // ---- slot 1: match_dma (0x4001_0000) ----
  logic mm2s_irq, s2mm_irq;

  axis_dma #(
    .Mm2sWidth(64),
    .S2mmWidth(64)
  ) u_dma (
    .clk_i, .rst_ni, .cfg_len_width_i,
    `PL_SHELL_SLOT(1),
    `PL_SHELL_HP0,
    .mm2s_tdata_o(src_tdata), .mm2s_tvalid_o(src_tvalid), .mm2s_tready_i(src_tready), .mm2s_tlast_o(src_tlast),
    .s2mm_tdata_i(knn_tdata), .s2mm_tvalid_i(knn_tvalid), .s2mm_tready_o(knn_tready),
    .s2mm_tlast_i(knn_tlast && !fault_drop_tlast_i),
    .mm2s_introut_o(mm2s_irq), .s2mm_introut_o(s2mm_irq)
  );

  // IRQ_F2P[0] = match_accel done, [1] = match_dma (S2MM completion / any DMA error)
  assign irq_o = {14'd0, mm2s_irq || s2mm_irq, match_irq};
endmodule
