// Show-ahead synchronous FIFO (registers / distributed RAM) with an occupancy count: the one FIFO of the covis
// RTL (the FAST corner queue, the ORB read/write engines' beat buffers and keypoint/tag queues, the HP arbiter's
// response-routing queues).
//
// Reset (rst_ni, active low): asynchronous by default (lowRISC style, the PL-shell blocks on the PS reset);
// SyncReset = 1 for the accelerator IPs, which register ap_rst_n once and reset synchronously (as a Vitis HLS
// export does), so the FIFO resets the way the block around it does.
module prim_fifo_sync #(
  parameter int unsigned DEPTH      = 16,  // power of two
  parameter int unsigned DW         = 32,
  parameter bit          SyncReset  = 1'b0,
  localparam int unsigned AW        = $clog2(DEPTH)
) (
  input  logic          clk_i,
  input  logic          rst_ni,
  input  logic          push_i,
  input  logic [DW-1:0] data_i,
  output logic          full_o,
  input  logic          pop_i,
  output logic [DW-1:0] data_o,
  output logic          empty_o,
  output logic [AW:0]   count_o
);

  logic [DW-1:0] mem_q [DEPTH];
  logic [AW:0]   wptr_q, rptr_q, wptr_d, rptr_d;  // one extra bit tells full from empty

  assign wptr_d = wptr_q + {{AW{1'b0}}, push_i && !full_o};
  assign rptr_d = rptr_q + {{AW{1'b0}}, pop_i && !empty_o};

  if (SyncReset) begin : g_sync_reset
    always_ff @(posedge clk_i) begin
      if (!rst_ni) begin
        wptr_q <= '0;
        rptr_q <= '0;
      end else begin
        wptr_q <= wptr_d;
        rptr_q <= rptr_d;
      end
    end
  end else begin : g_async_reset
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        wptr_q <= '0;
        rptr_q <= '0;
      end else begin
        wptr_q <= wptr_d;
        rptr_q <= rptr_d;
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (push_i && !full_o) mem_q[wptr_q[AW-1:0]] <= data_i;
  end

  assign count_o = wptr_q - rptr_q;
  assign empty_o = wptr_q == rptr_q;
  assign full_o  = wptr_q[AW] != rptr_q[AW] && wptr_q[AW-1:0] == rptr_q[AW-1:0];
  assign data_o  = mem_q[rptr_q[AW-1:0]];

endmodule
