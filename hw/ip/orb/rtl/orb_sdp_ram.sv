// Simple dual-port RAM (one write port, one synchronous read port with enable): maps onto one block RAM
// primitive per 18/36 Kib. Read and write of the same address in one cycle return the old word; the users never
// do that (see orb_resize).
module orb_sdp_ram #(
  parameter int unsigned DEPTH = 2048,
  parameter int unsigned DW    = 22,
  localparam int unsigned AW   = $clog2(DEPTH)
) (
  input  logic          clk_i,
  input  logic          we_i,
  input  logic [AW-1:0] waddr_i,
  input  logic [DW-1:0] wdata_i,
  input  logic          re_i,
  input  logic [AW-1:0] raddr_i,
  output logic [DW-1:0] rdata_o
);

  logic [DW-1:0] mem [DEPTH];
  logic [DW-1:0] rdata_q;

  // No reset: every word is written before it is read (tables at start, row buffer one source row ahead).
  always_ff @(posedge clk_i) begin
    if (we_i) mem[waddr_i] <= wdata_i;
  end
  always_ff @(posedge clk_i) begin
    if (re_i) rdata_q <= mem[raddr_i];
  end
  assign rdata_o = rdata_q;

endmodule
