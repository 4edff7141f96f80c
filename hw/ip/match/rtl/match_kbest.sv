// Sorted k-best list of one lane (k = 1..4) and its result copy. The list takes one candidate per clock; the
// result copy is what the emitter reads while the list already serves the next batch, so emitting overlaps the
// next scan.
//
// Insertion: all four slots compare at once (`slot <= candidate`); slot j takes the candidate when it is the first
// strictly greater slot, its predecessor's entry when both are greater. Slots at or beyond k hold distance 0 and
// never move; empty slots hold the all-ones sentinel. A candidate goes behind equal distances, and candidates
// arrive in ascending train index, so ties keep the lower index first: cv::BFMatcher's rule (KnnInsert).
module match_kbest #(
  parameter int unsigned DistW = 9,   // all ones = "no neighbour"; real distances are smaller
  parameter int unsigned IdxW  = 12
) (
  input  logic                 clk_i,
  input  logic                 init_i,     // clear the list for a new batch
  input  logic [2:0]           k_i,        // 1..4
  input  logic                 c_valid_i,
  input  logic [DistW-1:0]     c_dist_i,
  input  logic [IdxW-1:0]      c_idx_i,
  input  logic                 cap_i,      // copy the list into the result registers
  output logic [4*DistW-1:0]   res_dist_o,
  output logic [4*IdxW-1:0]    res_idx_o
);

  logic [DistW-1:0] dist_q [4];
  logic [IdxW-1:0]  idx_q  [4];
  logic [3:0]       le;
  always_comb begin
    for (int j = 0; j < 4; j++) le[j] = dist_q[j] <= c_dist_i;
  end

  always_ff @(posedge clk_i) begin
    if (init_i) begin
      for (int j = 0; j < 4; j++) begin
        dist_q[j] <= (3'(j) < k_i) ? '1 : '0;
        idx_q[j]  <= '0;
      end
    end else if (c_valid_i) begin
      for (int j = 0; j < 4; j++) begin
        if (!le[j]) begin
          if (j == 0 || le[j == 0 ? 0 : j-1]) begin
            dist_q[j] <= c_dist_i;
            idx_q[j]  <= c_idx_i;
          end else begin
            dist_q[j] <= dist_q[j == 0 ? 0 : j-1];
            idx_q[j]  <= idx_q[j == 0 ? 0 : j-1];
          end
        end
      end
    end
  end

  logic [DistW-1:0] res_dist_q [4];
  logic [IdxW-1:0]  res_idx_q  [4];
  always_ff @(posedge clk_i) begin
    if (cap_i) begin
      for (int j = 0; j < 4; j++) begin
        res_dist_q[j] <= dist_q[j];
        res_idx_q[j]  <= idx_q[j];
      end
    end
  end
  for (genvar j = 0; j < 4; j++) begin : g_out
    assign res_dist_o[DistW*j +: DistW] = res_dist_q[j];
    assign res_idx_o[IdxW*j +: IdxW]    = res_idx_q[j];
  end

endmodule
