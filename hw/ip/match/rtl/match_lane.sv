// One matcher lane: holds one query descriptor and keeps its k best train rows while the core broadcasts the
// train set past every lane (query-stationary, train-broadcast). A lane never stalls: the core feeds it one
// train word per cycle and the lane pipeline has a fixed depth, so lanes need no handshakes of their own.
//
// Squared L2 is computed as |q|^2 + |t|^2 - 2 q.t: the lane only accumulates the dot product, whose byte
// products the core computes two lanes per DSP48 (the train byte is the shared multiplicand), and |t|^2 comes
// from one shared unit in the core. |q|^2 is computed by that unit while the query streams in. All integer, so
// the identity is exact and the result equals the golden sum of squared differences bit for bit.
//
// Timing (cycle 0 = the core issues a train-memory read):
//   1: train word and query word valid; popcount of q XOR t (Hamming), registered
//   2: eight byte products (from the core, registered there) summed, registered as `part`
//   3: accumulate over the words of one train row; candidate distance registered
//   4: sorted insertion into the k-best list (ties keep the earlier, i.e. lower, train index)
module match_lane #(
  parameter int unsigned IdxW  = 15,  // train index width
  parameter int unsigned DistW = 26   // distance width; all-ones is the "no neighbour" sentinel
) (
  input  logic                 clk_i,
  // Query store write port (LOAD_Q): 64-bit word `q_waddr_i` of this lane's query.
  input  logic                 q_we_i,
  input  logic [5:0]           q_waddr_i,
  input  logic [63:0]          q_wdata_i,
  // |q|^2, written by the core once the whole query has passed its norm unit.
  input  logic                 qn_we_i,
  input  logic [24:0]          qn_i,
  // Cycle 1 of the scan.
  input  logic                 l2_i,        // 1: squared L2 on bytes, 0: Hamming on 256 bits
  input  logic [255:0]         t_word_i,    // Hamming: the whole train descriptor
  input  logic [5:0]           q_word_i,    // L2: index of the 64-bit query word the train word meets
  output logic [63:0]          q_l2_o,      // L2: that query word, to the core's multipliers
  // Cycle 2: the byte products q_i * t_i of the current word.
  input  logic [8*16-1:0]      prod_i,
  // Cycle 3: control and |t|^2 of the current train row (valid on its last word).
  input  logic                 c_valid_i,
  input  logic                 c_first_i,
  input  logic                 c_last_i,
  input  logic [IdxW-1:0]      c_idx_i,
  input  logic [24:0]          c_tn_i,
  // k-best list control.
  input  logic                 kb_init_i,   // clear the list for a new batch
  input  logic [2:0]           k_i,         // 1..4
  // Read-out for EMIT.
  output logic [4*DistW-1:0]   kb_dist_o,
  output logic [4*IdxW-1:0]    kb_idx_o
);

  // ---------------------------------------------------------------------------------------------------------
  // Query store: the first 256 bits in flip-flops for Hamming (read all at once), every word in a 64 x 64
  // distributed RAM for L2 (read one word per cycle).
  logic [255:0] ham_q;
  logic [63:0]  l2_mem [64];
  always_ff @(posedge clk_i) begin
    if (q_we_i) l2_mem[q_waddr_i] <= q_wdata_i;
  end
  for (genvar w = 0; w < 4; w++) begin : g_ham
    always_ff @(posedge clk_i) begin
      if (q_we_i && q_waddr_i == 6'(w)) ham_q[64*w +: 64] <= q_wdata_i;
    end
  end
  assign q_l2_o = l2_mem[q_word_i];

  logic [24:0] qn_q;
  always_ff @(posedge clk_i) begin
    if (qn_we_i) qn_q <= qn_i;
  end

  // ---------------------------------------------------------------------------------------------------------
  // Cycle 1: popcount of q XOR t.
  logic [8:0] popcount;
  match_popcount u_popcount (.a_i(ham_q), .b_i(t_word_i), .count_o(popcount));

  logic [8:0] pc_q;
  always_ff @(posedge clk_i) begin
    pc_q <= popcount;
  end

  // ---------------------------------------------------------------------------------------------------------
  // Cycle 2: sum of the eight byte products.
  logic [16:0] p2 [4];
  logic [17:0] p4 [2];
  logic [18:0] psum;
  always_comb begin
    for (int i = 0; i < 4; i++) p2[i] = 17'(prod_i[32*i +: 16]) + 17'(prod_i[32*i+16 +: 16]);
    for (int i = 0; i < 2; i++) p4[i] = 18'(p2[2*i]) + 18'(p2[2*i+1]);
    psum = 19'(p4[0]) + 19'(p4[1]);
  end

  logic [18:0] part_q;
  always_ff @(posedge clk_i) begin
    part_q <= l2_i ? psum : 19'(pc_q);
  end

  // ---------------------------------------------------------------------------------------------------------
  // Cycle 3: accumulate one train row; L2 distance = |q|^2 + |t|^2 - 2 q.t (never negative).
  logic [24:0]      acc_q, acc_d;
  logic [26:0]      l2_dist;
  logic             cand_valid_q;
  logic [DistW-1:0] cand_dist_q;
  logic [IdxW-1:0]  cand_idx_q;
  assign acc_d   = (c_first_i ? 25'd0 : acc_q) + 25'(part_q);
  assign l2_dist = 27'(qn_q) + 27'(c_tn_i) - {1'b0, acc_d, 1'b0};
  always_ff @(posedge clk_i) begin
    if (c_valid_i) acc_q <= acc_d;
    cand_valid_q <= c_valid_i && c_last_i;
    cand_dist_q  <= l2_i ? DistW'(l2_dist) : DistW'(acc_d);
    cand_idx_q   <= c_idx_i;
  end
  logic unused_dist_msb;
  assign unused_dist_msb = l2_dist[26];  // the true distance is < 2^25

  // ---------------------------------------------------------------------------------------------------------
  // Cycle 4: insertion into the sorted list. Slots at or beyond k hold distance 0, so they compare as "not
  // greater" and never move; a candidate equal to a slot goes behind it, which is cv::BFMatcher's tie rule
  // because train indices arrive in ascending order.
  logic [DistW-1:0] kb_dist_q [4];
  logic [IdxW-1:0]  kb_idx_q  [4];
  logic [3:0]       le;   // slot j's distance <= candidate
  always_comb begin
    for (int j = 0; j < 4; j++) le[j] = kb_dist_q[j] <= cand_dist_q;
  end

  always_ff @(posedge clk_i) begin
    if (kb_init_i) begin
      for (int j = 0; j < 4; j++) begin
        kb_dist_q[j] <= (3'(j) < k_i) ? '1 : '0;
        kb_idx_q[j]  <= '0;
      end
    end else if (cand_valid_q) begin
      for (int j = 0; j < 4; j++) begin
        if (!le[j]) begin
          if (j == 0 || le[j == 0 ? 0 : j-1]) begin
            kb_dist_q[j] <= cand_dist_q;
            kb_idx_q[j]  <= cand_idx_q;
          end else begin
            kb_dist_q[j] <= kb_dist_q[j == 0 ? 0 : j-1];
            kb_idx_q[j]  <= kb_idx_q[j == 0 ? 0 : j-1];
          end
        end
      end
    end
  end

  for (genvar j = 0; j < 4; j++) begin : g_out
    assign kb_dist_o[DistW*j +: DistW] = kb_dist_q[j];
    assign kb_idx_o[IdxW*j +: IdxW]    = kb_idx_q[j];
  end

endmodule
