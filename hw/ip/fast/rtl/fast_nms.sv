// 3x3 non-maximum suppression on the score raster: keep a centre whose score is strictly greater than each of
// its 8 neighbours (non-corners are 0, so a kept centre always has score >= 1), as cv::FAST does.
//
// Scores enter one per enabled step in raster order; two score lines sit in a column-packed block RAM. The
// decision for the score entered at step n is on keep_o/centre_o during step n + 2 (combinational from the
// window registers) for the centre one line and one column before it.
module fast_nms #(
  parameter int unsigned DEPTH = 2048,
  localparam int unsigned AW = $clog2(DEPTH)
) (
  input  logic          clk_i,
  input  logic          en_i,
  input  logic [AW-1:0] addr_i,    // column of the entering score
  input  logic [7:0]    score_i,
  output logic          keep_o,
  output logic [7:0]    centre_o
);

  logic [3*8-1:0] col;
  fast_line_buffer #(.DEPTH(DEPTH), .LINES(2), .DW(8)) u_lines (
    .clk_i,
    .en_i,
    .addr_i,
    .data_i (score_i),
    .col_o  (col)
  );

  // Element (c, r) at [(c*3 + r)*8 +: 8]: c columns and r lines before the newest score.
  logic [9*8-1:0] win_q;
  always_ff @(posedge clk_i) begin
    if (en_i) win_q <= {win_q[6*8-1:0], col};
  end

  logic [7:0] centre;
  assign centre = win_q[(1*3 + 1)*8 +: 8];

  always_comb begin
    keep_o = 1'b1;
    for (int k = 0; k < 9; k++) begin
      if (k != 4 && win_q[k*8 +: 8] >= centre) keep_o = 1'b0;
    end
  end
  assign centre_o = centre;

endmodule
