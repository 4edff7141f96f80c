// Column-packed line buffer: one word per column holds the LINES previous lines of that column, so a single
// simple-dual-port block RAM (synchronous read, one write) serves all lines at one pixel per step.
//
// Each enabled step takes (addr_i, data_i). One step later col_o presents that column, element j = the pixel j
// lines above it (element 0 = data_i itself), and on the following step the shifted column is written back.
// Write (previous column) and read (this column) never hit the same address when the line is at least 2 wide;
// for a 1-wide line the read returns stale data, which the FAST core never uses (no 1-wide image has a
// scanned pixel).
module fast_line_buffer #(
  parameter int unsigned DEPTH = 2048,  // longest line
  parameter int unsigned LINES = 6,     // lines kept in memory
  parameter int unsigned DW    = 8,     // bits per element
  localparam int unsigned AW   = $clog2(DEPTH)
) (
  input  logic                     clk_i,
  input  logic                     en_i,
  input  logic [AW-1:0]            addr_i,
  input  logic [DW-1:0]            data_i,
  output logic [(LINES+1)*DW-1:0]  col_o
);

  localparam int unsigned WordW = LINES * DW;

  logic [WordW-1:0] mem [DEPTH];
  logic [WordW-1:0] rdata_q;
  logic [AW-1:0]    addr_q;
  logic [DW-1:0]    data_q;

  // No reset: stale contents only reach pixels the core forces to zero (see fast_core).
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      rdata_q <= mem[addr_i];
      addr_q  <= addr_i;
      data_q  <= data_i;
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i) mem[addr_q] <= col_o[WordW-1:0];
  end

  assign col_o = {rdata_q, data_q};

endmodule
