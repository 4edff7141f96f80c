// orb_moments: the intensity-centroid moments of one keypoint (docs/kernels/orb.md section 4), accumulated on the
// read-data stream as the raw 31x31 disc arrives, so no buffer holds the raw patch and the moments are ready when
// the last raw row has been read.
//
// A beat is word j of patch row `row` (v = row - 15); its byte `lane` is patch column c = 8j + lane - off, i.e.
// u = ubase + lane with ubase = 8j - off - 15. Pixels outside |u| <= umax[|v|] are masked to zero. Per beat
//   m10 += ubase * S + W,  m01 += v * S,  S = sum of the masked bytes, W = sum lane * byte,
// which needs two small multipliers instead of eight. Three register stages; the sums are exact integers
// (|m| <= 255 * 2448 < 2^20).
module orb_moments (
  input  logic        clk_i,
  input  logic        rst_i,
  input  logic        valid_i,
  input  logic [63:0] data_i,
  input  logic [4:0]  row_i,    // 0..30
  input  logic [2:0]  word_i,   // j
  input  logic [2:0]  off_i,    // (x - 15) & 7
  input  logic        last_i,   // last beat of this keypoint's disc
  input  logic        slot_i,
  output logic        done_o,   // one cycle: m10_o / m01_o are the moments of slot_o
  output logic        slot_o,
  output logic [31:0] m10_o,
  output logic [31:0] m01_o
);

  // ---------------- stage 1: mask
  logic        s1_valid_q, s1_last_q, s1_slot_q;
  logic [63:0] s1_pix_q;
  logic signed [6:0] s1_ubase_q;
  logic signed [5:0] s1_v_q;

  logic signed [5:0] v;
  logic [3:0]        av, av_umax;
  logic signed [6:0] um, ubase;
  logic [63:0]       masked;
  assign v  = $signed({1'b0, row_i}) - 6'sd15;
  assign av = v[5] ? 4'(-v) : v[3:0];
  orb_moments_umax u_umax (.av_i(av), .umax_o(av_umax));
  always_comb begin
    um = $signed({3'b000, av_umax});
    ubase = $signed({1'b0, word_i, 3'b000}) - $signed({4'b0000, off_i}) - 7'sd15;
    for (int l = 0; l < 8; l++) begin
      logic signed [6:0] u;
      u = ubase + 7'(l);
      masked[8*l +: 8] = (u >= -um && u <= um) ? data_i[8*l +: 8] : 8'd0;
    end
  end

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      s1_valid_q <= 1'b0;
      s1_last_q <= 1'b0;
      s1_slot_q <= 1'b0;
      s1_pix_q <= '0;
      s1_ubase_q <= '0;
      s1_v_q <= '0;
    end else begin
      s1_valid_q <= valid_i;
      s1_last_q <= valid_i && last_i;
      if (valid_i) begin
        s1_slot_q <= slot_i;
        s1_pix_q <= masked;
        s1_ubase_q <= ubase;
        s1_v_q <= v;
      end
    end
  end

  // ---------------- stage 2: S and W
  logic        s2_valid_q, s2_last_q, s2_slot_q;
  logic [10:0] s2_sum_q;
  logic [12:0] s2_wsum_q;
  logic signed [6:0] s2_ubase_q;
  logic signed [5:0] s2_v_q;

  // W = sum_l l * p_l as the sum of the suffix sums p_k + ... + p_7 for k = 1..7: adders only (no constant
  // multipliers, which would otherwise be mapped to DSP slices).
  logic [10:0] sum, suffix;
  logic [12:0] wsum;
  always_comb begin
    suffix = '0;
    wsum = '0;
    for (int l = 7; l >= 1; l--) begin
      suffix = suffix + 11'(s1_pix_q[8*l +: 8]);
      wsum = wsum + 13'(suffix);
    end
    sum = suffix + 11'(s1_pix_q[7:0]);
  end

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      s2_valid_q <= 1'b0;
      s2_last_q <= 1'b0;
      s2_slot_q <= 1'b0;
      s2_sum_q <= '0;
      s2_wsum_q <= '0;
      s2_ubase_q <= '0;
      s2_v_q <= '0;
    end else begin
      s2_valid_q <= s1_valid_q;
      s2_last_q <= s1_last_q;
      if (s1_valid_q) begin
        s2_slot_q <= s1_slot_q;
        s2_sum_q <= sum;
        s2_wsum_q <= wsum;
        s2_ubase_q <= s1_ubase_q;
        s2_v_q <= s1_v_q;
      end
    end
  end

  // ---------------- stage 3: accumulate; a keypoint's last beat emits and clears
  logic signed [31:0] acc10_q, acc01_q, t10, t01, next10, next01;
  always_comb begin
    t10 = 32'(s2_ubase_q * $signed({1'b0, s2_sum_q})) + $signed({19'd0, s2_wsum_q});
    t01 = 32'(s2_v_q * $signed({1'b0, s2_sum_q}));
    next10 = acc10_q + t10;
    next01 = acc01_q + t01;
  end

  logic        done_q, slot_q;
  logic [31:0] m10_q, m01_q;
  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      acc10_q <= '0;
      acc01_q <= '0;
      done_q <= 1'b0;
      slot_q <= 1'b0;
      m10_q <= '0;
      m01_q <= '0;
    end else begin
      done_q <= s2_valid_q && s2_last_q;
      if (s2_valid_q) begin
        if (s2_last_q) begin
          acc10_q <= '0;
          acc01_q <= '0;
          m10_q <= next10;
          m01_q <= next01;
          slot_q <= s2_slot_q;
        end else begin
          acc10_q <= next10;
          acc01_q <= next01;
        end
      end
    end
  end

  assign done_o = done_q;
  assign slot_o = slot_q;
  assign m10_o = m10_q;
  assign m01_o = m01_q;

endmodule
