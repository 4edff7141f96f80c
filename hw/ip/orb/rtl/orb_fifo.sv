// Show-ahead synchronous FIFO with an occupancy count: the read engine sizes its requests by the free space
// (credits) and the write engines issue a burst only when all its beats are buffered.
module orb_fifo #(
  parameter int unsigned DEPTH = 32,  // power of two
  parameter int unsigned DW    = 64,
  localparam int unsigned AW   = $clog2(DEPTH)
) (
  input  logic          clk_i,
  input  logic          rst_i,
  input  logic          push_i,
  input  logic [DW-1:0] data_i,
  output logic          full_o,
  input  logic          pop_i,
  output logic [DW-1:0] data_o,
  output logic          empty_o,
  output logic [AW:0]   count_o
);

  logic [DW-1:0] mem [DEPTH];
  logic [AW:0]   wptr_q, rptr_q;  // one extra bit tells full from empty

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      wptr_q <= '0;
      rptr_q <= '0;
    end else begin
      if (push_i && !full_o) wptr_q <= wptr_q + 1'b1;
      if (pop_i && !empty_o) rptr_q <= rptr_q + 1'b1;
    end
  end

  always_ff @(posedge clk_i) begin
    if (push_i && !full_o) mem[wptr_q[AW-1:0]] <= data_i;
  end

  assign count_o = wptr_q - rptr_q;
  assign empty_o = wptr_q == rptr_q;
  assign full_o  = count_o == (AW+1)'(DEPTH);
  assign data_o  = mem[rptr_q[AW-1:0]];

endmodule
