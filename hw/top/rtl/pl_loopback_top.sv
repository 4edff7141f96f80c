// Twin top for testing the PL plumbing alone: the GP0 crossbar and one stream DMA in slot 1
// (0x4001_0000) whose MM2S stream feeds its own S2MM, so a buffer goes DDR -> stream -> DDR. Slot 0 is left
// empty on purpose (an access there must answer DECERR). Ports and crossbar from the shared shell
// (pl_shell_*.svh): the C++ harness (sim/pl/) drives every top.
`include "pl_shell_defs.svh"

module pl_loopback_top (
`include "pl_shell_ports.svh"
);
  localparam int unsigned NumSlots = 2;
  localparam logic [NumSlots-1:0] SlotPresent = 2'b10;
`include "pl_shell_xbar.svh"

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
    `PL_SHELL_SLOT(1),
    `PL_SHELL_HP0,
    .mm2s_tdata_o(loop_tdata), .mm2s_tvalid_o(loop_tvalid), .mm2s_tready_i(loop_tready), .mm2s_tlast_o(loop_tlast),
    .s2mm_tdata_i(loop_tdata), .s2mm_tvalid_i(loop_tvalid), .s2mm_tready_o(loop_tready),
    .s2mm_tlast_i(loop_tlast && !fault_drop_tlast_i),
    .mm2s_introut_o(mm2s_irq), .s2mm_introut_o(s2mm_irq)
  );

  assign irq_o = {14'd0, mm2s_irq || s2mm_irq, 1'b0};
endmodule
