// Sorted K-best list (K = match_reg_pkg::MaxK) of one lane and its result copy. The list takes one candidate per
// clock; the result copy is what the emitter reads while the list already serves the next batch, so emitting
// overlaps the next scan.
//
// Insertion: all K slots compare at once (`slot <= candidate`); slot j takes the candidate when it is the first
// strictly greater slot, its predecessor's entry when both are greater. Empty slots hold the all-ones sentinel. A
// candidate goes behind equal distances, and candidates arrive in ascending train index, so ties keep the lower
// index first: cv::BFMatcher's rule (KnnInsert). The list always keeps the K best whatever k is: since (distance,
// index) is a total order the k best are its first k slots, and the emitter reads only those. Clearing is then a
// synchronous set of the distances (free in the flip-flops) instead of a k-dependent pattern, and the indices need
// no clearing at all (a sentinel distance means "no neighbour").
module match_kbest #(
  parameter int unsigned DistW = 9,   // all ones = "no neighbour"; real distances are smaller
  parameter int unsigned IdxW  = 12,
  localparam int unsigned K    = match_reg_pkg::MaxK  // slots
) (
  input  logic                 clk_i,
  input  logic                 init_i,     // clear the list for a new batch
  input  logic                 c_valid_i,
  input  logic [DistW-1:0]     c_dist_i,
  input  logic [IdxW-1:0]      c_idx_i,
  input  logic                 cap_i,      // copy the list into the result registers
  output logic [K*DistW-1:0]   res_dist_o,
  output logic [K*IdxW-1:0]    res_idx_o
);

  logic [DistW-1:0] dist_q [K];
  logic [IdxW-1:0]  idx_q  [K];
  logic [K-1:0]     le;
  always_comb begin
    for (int j = 0; j < K; j++) le[j] = dist_q[j] <= c_dist_i;
  end

  // Slot j: the candidate when it is the first strictly greater slot, else its predecessor's entry.
  logic [DistW-1:0] dist_in [K];
  logic [IdxW-1:0]  idx_in  [K];
  always_comb begin
    for (int j = 0; j < K; j++) begin
      dist_in[j] = (j == 0 || le[j == 0 ? 0 : j-1]) ? c_dist_i : dist_q[j == 0 ? 0 : j-1];
      idx_in[j]  = (j == 0 || le[j == 0 ? 0 : j-1]) ? c_idx_i  : idx_q[j == 0 ? 0 : j-1];
    end
  end
  always_ff @(posedge clk_i) begin
    for (int j = 0; j < K; j++) begin
      if (init_i) dist_q[j] <= '1;
      else if (c_valid_i && !le[j]) dist_q[j] <= dist_in[j];
      // The index needs no clearing: it is read only behind a real distance.
      if (c_valid_i && !le[j]) idx_q[j] <= idx_in[j];
    end
  end

  logic [DistW-1:0] res_dist_q [K];
  logic [IdxW-1:0]  res_idx_q  [K];
  always_ff @(posedge clk_i) begin
    if (cap_i) begin
      for (int j = 0; j < K; j++) begin
        res_dist_q[j] <= dist_q[j];
        res_idx_q[j]  <= idx_q[j];
      end
    end
  end
  for (genvar j = 0; j < K; j++) begin : g_out
    assign res_dist_o[DistW*j +: DistW] = res_dist_q[j];
    assign res_idx_o[IdxW*j +: IdxW]    = res_idx_q[j];
  end

endmodule
