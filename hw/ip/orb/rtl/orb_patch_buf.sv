// orb_patch_buf: one copy of the patch buffer, 64-bit words (one memory beat each), one write port for the fetch
// and one registered read port (a simple dual-port block RAM). orb_patch_core keeps two copies written together so
// that the compute side reads two words per cycle (the two sample points of a BRIEF test, or the two words of a
// Harris row) while the fetch fills the other slot.
module orb_patch_buf #(
  parameter int unsigned DEPTH = 512,
  localparam int unsigned AW = $clog2(DEPTH)
) (
  input  logic          clk_i,
  input  logic          we_i,
  input  logic [AW-1:0] waddr_i,
  input  logic [63:0]   wdata_i,
  input  logic          re_i,
  input  logic [AW-1:0] raddr_i,
  output logic [63:0]   rdata_o
);

  logic [63:0] mem [DEPTH];
  logic [63:0] rdata_q;

  always_ff @(posedge clk_i) begin
    if (we_i) mem[waddr_i] <= wdata_i;
  end

  always_ff @(posedge clk_i) begin
    if (re_i) rdata_q <= mem[raddr_i];
  end

  assign rdata_o = rdata_q;

endmodule
