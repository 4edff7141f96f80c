// Hamming lane: one 256-bit query against the broadcast train row, one distance per clock. The query is double
// buffered (the loader fills the shadow while the lane scans with the active copy), so loading the next batch
// overlaps the scan. Flip-flops only: 512 per lane, no LUTs for the buffer.
//
// Timing (cycle 0 = the core issues the train-memory read): cycle 1 train row valid, popcount of q XOR t,
// registered; cycle 2 the distance is this lane's candidate.
module match_ham_lane (
  input  logic         clk_i,
  input  logic         q_we_i,     // write 64-bit word q_word_i of the shadow query
  input  logic [1:0]   q_word_i,
  input  logic [63:0]  q_wdata_i,
  input  logic         swap_i,     // the shadow becomes the active query
  input  logic [255:0] t_row_i,    // cycle 1
  input  logic         idle_i,     // not a Hamming run: hold dist_o at 0 (lets the core OR it with the L2 candidate)
  output logic [8:0]   dist_o      // cycle 2
);

  logic [255:0] shadow_q, active_q;
  for (genvar w = 0; w < 4; w++) begin : g_word
    always_ff @(posedge clk_i) begin
      if (q_we_i && q_word_i == 2'(w)) shadow_q[64*w +: 64] <= q_wdata_i;
    end
  end
  always_ff @(posedge clk_i) begin
    if (swap_i) active_q <= shadow_q;
  end

  logic [8:0] count;
  match_popcount u_popcount (.a_i(active_q), .b_i(t_row_i), .count_o(count));

  always_ff @(posedge clk_i) begin
    dist_o <= idle_i ? 9'd0 : count;  // a synchronous reset: free in the flip-flop
  end

endmodule
