// One matcher lane: holds one query descriptor and keeps its k best train rows while the core broadcasts the
// train set past every lane (query-stationary, train-broadcast). A lane never stalls: the core feeds it one
// train word per cycle and the lane pipeline has a fixed depth, so lanes need no handshakes of their own.
//
// Pipeline (all lanes in lockstep, control sideband in match_core):
//   A: XOR (Hamming, 256 bits) / absolute byte differences (L2, one 64-bit word = 8 bytes), registered
//   B: popcount / sum of 8 squared differences, registered
//   C: accumulate over the words of one train descriptor (L2 only), registered candidate
//   D: sorted insertion into the k-best list (ties keep the earlier, i.e. lower, train index)
module match_lane #(
  parameter int unsigned QDepth = 16,  // 256-bit query words per lane (352 bytes need 11)
  parameter int unsigned IdxW   = 15,  // train index width
  parameter int unsigned DistW  = 26,  // distance width; all-ones is the "no neighbour" sentinel
  parameter int unsigned SqDsp  = 8    // squarers per lane written as multiplications (DSP48); the rest are
                                       // shift-and-add in LUTs, so the DSP count of the whole IP can be capped
) (
  input  logic                     clk_i,
  // Query store write port (LOAD_Q): 64-bit word `q_waddr_i` of this lane's query.
  input  logic                     q_we_i,
  input  logic [5:0]               q_waddr_i,
  input  logic [63:0]              q_wdata_i,
  // Stage A inputs: the train word read from the train memory and which query word it meets.
  input  logic                     l2_i,        // 1: squared L2 on bytes, 0: Hamming on 256 bits
  input  logic [255:0]             t_word_i,    // Hamming: whole descriptor; L2: word t_sel_i is used
  input  logic [1:0]               t_sel_i,
  input  logic [5:0]               q_word_i,    // L2: index of the 64-bit query word (Hamming: 0)
  // Stage C control (delayed by the core to line up with this lane's stage B output).
  input  logic                     c_valid_i,
  input  logic                     c_first_i,
  input  logic                     c_last_i,
  input  logic [IdxW-1:0]          c_idx_i,
  // k-best list control.
  input  logic                     kb_init_i,   // clear the list for a new batch
  input  logic [2:0]               k_i,         // 1..4
  // Read-out for EMIT.
  output logic [4*DistW-1:0]       kb_dist_o,
  output logic [4*IdxW-1:0]        kb_idx_o
);

  localparam int unsigned QAw = $clog2(QDepth);

  // ---------------------------------------------------------------------------------------------------------
  // Query store: four 64-bit banks (bank b holds query words 4a+b at address a) so that Hamming reads the
  // whole 256-bit descriptor at once and L2 reads any single word. Asynchronous read: distributed RAM.
  logic [63:0] q_rd [4];
  for (genvar b = 0; b < 4; b++) begin : g_qbank
    logic [63:0] mem [QDepth];
    always_ff @(posedge clk_i) begin
      if (q_we_i && q_waddr_i[1:0] == 2'(b)) mem[q_waddr_i[QAw+1:2]] <= q_wdata_i;
    end
    assign q_rd[b] = mem[q_word_i[QAw+1:2]];
  end

  // ---------------------------------------------------------------------------------------------------------
  // Stage A.
  logic [255:0] x_q;          // q XOR t (Hamming)
  logic [63:0]  d_q;          // |q_i - t_i| per byte (L2)
  logic [63:0]  q_l2, t_l2;
  assign q_l2 = q_rd[q_word_i[1:0]];
  assign t_l2 = t_word_i[64*t_sel_i +: 64];

  logic [63:0] d_d;
  always_comb begin
    for (int i = 0; i < 8; i++) begin
      d_d[8*i +: 8] = (q_l2[8*i +: 8] > t_l2[8*i +: 8]) ? q_l2[8*i +: 8] - t_l2[8*i +: 8]
                                                         : t_l2[8*i +: 8] - q_l2[8*i +: 8];
    end
  end

  always_ff @(posedge clk_i) begin
    x_q <= {q_rd[3], q_rd[2], q_rd[1], q_rd[0]} ^ t_word_i;
    d_q <= d_d;
  end

  // ---------------------------------------------------------------------------------------------------------
  // Stage B: popcount as an explicit adder tree (a linear sum would synthesise to a 256-deep chain).
  logic [2:0] pc4 [64];
  logic [3:0] pc8 [32];
  logic [4:0] pc16 [16];
  logic [5:0] pc32 [8];
  logic [6:0] pc64 [4];
  logic [7:0] pc128 [2];
  logic [8:0] popcount;
  always_comb begin
    for (int i = 0; i < 64; i++) begin
      pc4[i] = 3'(x_q[4*i]) + 3'(x_q[4*i+1]) + 3'(x_q[4*i+2]) + 3'(x_q[4*i+3]);
    end
    for (int i = 0; i < 32; i++) pc8[i] = 4'(pc4[2*i]) + 4'(pc4[2*i+1]);
    for (int i = 0; i < 16; i++) pc16[i] = 5'(pc8[2*i]) + 5'(pc8[2*i+1]);
    for (int i = 0; i < 8; i++) pc32[i] = 6'(pc16[2*i]) + 6'(pc16[2*i+1]);
    for (int i = 0; i < 4; i++) pc64[i] = 7'(pc32[2*i]) + 7'(pc32[2*i+1]);
    for (int i = 0; i < 2; i++) pc128[i] = 8'(pc64[2*i]) + 8'(pc64[2*i+1]);
    popcount = 9'(pc128[0]) + 9'(pc128[1]);
  end

  logic [15:0] sq [8];
  for (genvar i = 0; i < 8; i++) begin : g_sq
    logic [7:0] d;
    assign d = d_q[8*i +: 8];
    if (i < SqDsp) begin : g_dsp
      assign sq[i] = 16'(d) * 16'(d);
    end else begin : g_lut
      // Shift-and-add keeps this squarer out of the DSP columns.
      always_comb begin
        sq[i] = '0;
        for (int b = 0; b < 8; b++) begin
          if (d[b]) sq[i] = sq[i] + (16'(d) << b);
        end
      end
    end
  end
  logic [16:0] sq2 [4];
  logic [17:0] sq4 [2];
  logic [18:0] sqsum;
  always_comb begin
    for (int i = 0; i < 4; i++) sq2[i] = 17'(sq[2*i]) + 17'(sq[2*i+1]);
    for (int i = 0; i < 2; i++) sq4[i] = 18'(sq2[2*i]) + 18'(sq2[2*i+1]);
    sqsum = 19'(sq4[0]) + 19'(sq4[1]);
  end

  logic [18:0] part_q;
  always_ff @(posedge clk_i) begin
    part_q <= l2_i ? sqsum : 19'(popcount);
  end

  // ---------------------------------------------------------------------------------------------------------
  // Stage C: accumulate the partial sums of one train descriptor into a candidate distance.
  logic [DistW-1:0] acc_q, acc_d;
  logic             cand_valid_q;
  logic [DistW-1:0] cand_dist_q;
  logic [IdxW-1:0]  cand_idx_q;
  assign acc_d = (c_first_i ? '0 : acc_q) + DistW'(part_q);
  always_ff @(posedge clk_i) begin
    if (c_valid_i) acc_q <= acc_d;
    cand_valid_q <= c_valid_i && c_last_i;
    cand_dist_q  <= acc_d;
    cand_idx_q   <= c_idx_i;
  end

  // ---------------------------------------------------------------------------------------------------------
  // Stage D: insertion into the sorted list. Slots at or beyond k hold distance 0, so they compare as "not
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
