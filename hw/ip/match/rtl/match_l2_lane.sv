// Squared-L2 lane: one query of up to 352 bytes against the broadcast train set, 32 bytes (one 256-bit train word)
// per clock. The distance is |q|^2 + |t|^2 - 2 q.t, exact in integers and equal to the golden sum of squared
// differences. The byte products come from the core's DSP48s: two lanes share each DSP (the train byte is the
// common multiplicand) and each pair of DSPs is cascaded, so this lane receives 16 sums of two byte products per
// clock instead of 32 products, which halves its adder tree. |t|^2 of every train row was computed while the train
// set loaded, |q|^2 while the query loaded.
//
// Centred = 1 (the odd lane of a DSP pair): the store holds q - 128 (the core flips bit 7 of every byte on the
// way in) so that the packed DSP operand fits the signed 25-bit port; its dot product is then sum (q - 128) t,
// and the core supplies |t|^2 - 256 sum(t) instead of |t|^2, which gives the same distance.
//
// The query store holds two queries (the active one and the one the loader fills next): four 64-bit banks, 32
// words deep (2 x 16 word slots, 11 used by SHOT352), read one 256-bit word per clock.
//
// Timing (cycle 0 = the core issues the train-memory read of word w and this store's read of word w):
//   1 query word valid (to the core's DSPs)             2 16 product pairs valid; 16 -> 4, registered
//   3 4 -> 1, registered                                 4 dot product of the row; at its last word the distance,
//   5 candidate (valid on a row's last word)                registered
module match_l2_lane #(
  parameter bit Centred = 1'b0
) (
  input  logic              clk_i,
  // Store write port (the loader): 64-bit bank `q_bank_i` of word `q_addr_i` ({buffer, word}).
  input  logic              q_we_i,
  input  logic [4:0]        q_addr_i,
  input  logic [1:0]        q_bank_i,
  input  logic [63:0]       q_wdata_i,
  // |q|^2 of the query being loaded, and the swap that makes it the active one.
  input  logic              qn_we_i,
  input  logic [24:0]       qn_i,
  input  logic              swap_i,
  // Cycle 0: read address ({active buffer, word}); cycle 1: the word.
  input  logic [4:0]        q_raddr_i,
  output logic [255:0]      q_word_o,
  // Cycle 2: 16 sums of two byte products (signed 18 bit; >= 0 unless Centred).
  input  logic [16*18-1:0]  psum_i,
  // Cycle 4: row control and the row's norm term (|t|^2, or |t|^2 - 256 sum(t) when Centred; signed).
  input  logic              c_valid_i,
  input  logic              c_first_i,
  input  logic              c_last_i,
  input  logic signed [26:0] c_tn_i,
  input  logic              idle_i,      // not an L2 run: hold cand_dist_o at 0
  // Cycle 5 (valid with the core's stage-5 row-end flag).
  output logic [24:0]       cand_dist_o
);

  for (genvar b = 0; b < 4; b++) begin : g_bank
    (* ram_style = "block" *) logic [63:0] mem [32];
    logic [63:0] rdata_q;
    always_ff @(posedge clk_i) begin
      if (q_we_i && q_bank_i == 2'(b)) mem[q_addr_i] <= q_wdata_i;
      rdata_q <= mem[q_raddr_i];
    end
    assign q_word_o[64*b +: 64] = rdata_q;
  end

  logic [24:0] qn_shadow_q, qn_q;
  always_ff @(posedge clk_i) begin
    if (qn_we_i) qn_shadow_q <= qn_i;
    if (swap_i) qn_q <= qn_shadow_q;
  end

  // The adder tree is built from match_add nodes (one carry chain each, see there).
  // Cycle 2: 16 -> 4 (|sum| < 8 * 2^16 < 2^19).
  logic signed [18:0] s8 [8];
  logic signed [19:0] s4 [4];
  logic signed [19:0] s4_q [4];
  for (genvar i = 0; i < 8; i++) begin : g_s8
    match_add #(.W(18)) u_add (.a_i(psum_i[18*(2*i) +: 18]), .b_i(psum_i[18*(2*i+1) +: 18]), .sum_o(s8[i]));
  end
  for (genvar i = 0; i < 4; i++) begin : g_s4
    match_add #(.W(19)) u_add (.a_i(s8[2*i]), .b_i(s8[2*i+1]), .sum_o(s4[i]));
  end
  always_ff @(posedge clk_i) begin
    for (int i = 0; i < 4; i++) s4_q[i] <= s4[i];
  end

  // Cycle 3: 4 -> 1 (|sum| < 32 * 2^16 = 2^21).
  logic signed [20:0] s2 [2];
  logic signed [21:0] part;
  logic signed [21:0] part_q;
  for (genvar i = 0; i < 2; i++) begin : g_s2
    match_add #(.W(20)) u_add (.a_i(s4_q[2*i]), .b_i(s4_q[2*i+1]), .sum_o(s2[i]));
  end
  match_add #(.W(21)) u_part (.a_i(s2[0]), .b_i(s2[1]), .sum_o(part));
  always_ff @(posedge clk_i) part_q <= part;

  // Cycle 4: dot product of the row (|.| < 352 * 255^2 < 2^25) and, on its last word, the distance, modulo 2^25
  // (the true distance is in [0, 2^25)).
  logic signed [25:0] acc_q, acc_d;
  logic [24:0] l2_dist;
  assign acc_d   = (c_first_i ? 26'sd0 : acc_q) + 26'(part_q);
  assign l2_dist = qn_q + 25'(c_tn_i) - {acc_d[23:0], 1'b0};
  always_ff @(posedge clk_i) begin
    if (c_valid_i) acc_q <= acc_d;
    cand_dist_o <= idle_i ? 25'd0 : l2_dist;
  end
  logic unused;
  assign unused = ^{acc_d[25:24], c_tn_i[26:25], Centred, c_last_i};

endmodule
