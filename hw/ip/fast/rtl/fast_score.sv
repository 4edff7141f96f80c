// FAST-9/16 score of the centre of a 7x7 window, pipelined over five enabled steps.
//
// With b_k = max(ring_k - v, 0) and d_k = max(v - ring_k, 0), the strength s = max over the 16 circular arcs of
// 9 ring pixels of the arc minimum, taken over both polarities. The pixel is a corner at threshold t exactly when
// s > t (all 9 pixels strictly brighter than v + t, or strictly darker than v - t), and its score (the largest
// threshold at which it is still a corner, as cv::FAST reports it) is s - 1. Saturating at 0 is exact: an arc
// whose minimum is <= 0 can never pass s > t >= 0.
//
// Stages: (1) ring differences, (2) minima over 2 and 4 neighbours, (3) minima over 8 and 9, (4) maxima over
// 8 arcs (32 -> 4), (5) the last 4-way max, threshold compare and the valid gate. The arc minima are a doubling
// tree and the maximum a balanced tree split 3 + 2, so no stage chains more than three 8-bit comparators.
module fast_score (
  input  logic            clk_i,
  input  logic            en_i,
  input  logic [7*7*8-1:0] win_i,       // element (c, r) at [(c*7 + r)*8 +: 8]: column x-c, row y-r
  input  logic            valid_i,      // the centre lies in the scanned region
  input  logic [7:0]      threshold_i,
  output logic [7:0]      score_o       // 0 when not a corner or not valid; 5 steps after win_i
);

  // Ring k as the window element index c*7 + r, with c = 3 - dx and r = 3 - dy for the OpenCV order
  // (dx, dy) = (0,3) (1,3) (2,2) (3,1) (3,0) (3,-1) (2,-2) (1,-3) (0,-3) (-1,-3) (-2,-2) (-3,-1) (-3,0) (-3,1)
  // (-2,2) (-1,3).
  function automatic int ring_elem(input int k);
    case (k)
      0: ring_elem = 21;
      1: ring_elem = 14;
      2: ring_elem = 8;
      3: ring_elem = 2;
      4: ring_elem = 3;
      5: ring_elem = 4;
      6: ring_elem = 12;
      7: ring_elem = 20;
      8: ring_elem = 27;
      9: ring_elem = 34;
      10: ring_elem = 40;
      11: ring_elem = 46;
      12: ring_elem = 45;
      13: ring_elem = 44;
      14: ring_elem = 36;
      15: ring_elem = 28;
      default: ring_elem = 15;
    endcase
  endfunction

  function automatic logic [7:0] min8(input logic [7:0] a, input logic [7:0] b);
    min8 = a < b ? a : b;
  endfunction

  function automatic logic [7:0] max8(input logic [7:0] a, input logic [7:0] b);
    max8 = a > b ? a : b;
  endfunction

  // Stage 1: saturated differences, brighter in [16*8-1:0], darker in [32*8-1:16*8].
  logic [32*8-1:0] diff_d, diff_q;
  logic [3:0]      valid_q;
  logic [7:0]      centre;
  assign centre = win_i[(3*7 + 3)*8 +: 8];
  always_comb begin
    for (int k = 0; k < 16; k++) begin
      logic [7:0] p;
      p = win_i[ring_elem(k)*8 +: 8];
      diff_d[k*8 +: 8]        = p > centre ? p - centre : 8'd0;
      diff_d[(16 + k)*8 +: 8] = centre > p ? centre - p : 8'd0;
    end
  end

  // Stage 2: m4[k] = min of ring k..k+3 (per polarity, indices mod 16).
  logic [32*8-1:0] m4_d, m4_q;
  always_comb begin
    for (int pol = 0; pol < 2; pol++) begin
      for (int k = 0; k < 16; k++) begin
        logic [7:0] a, b;
        a = min8(diff_q[(pol*16 + k)*8 +: 8], diff_q[(pol*16 + ((k + 1) % 16))*8 +: 8]);
        b = min8(diff_q[(pol*16 + ((k + 2) % 16))*8 +: 8], diff_q[(pol*16 + ((k + 3) % 16))*8 +: 8]);
        m4_d[(pol*16 + k)*8 +: 8] = min8(a, b);
      end
    end
  end

  // Stage 3: arc minimum m9[k] = min of ring k..k+8 = min(m4[k], m4[k+4], ring k+8).
  logic [32*8-1:0] diff2_q;  // ring differences delayed to line up with m4_q
  logic [32*8-1:0] m9_d, m9_q;
  always_comb begin
    for (int pol = 0; pol < 2; pol++) begin
      for (int k = 0; k < 16; k++) begin
        m9_d[(pol*16 + k)*8 +: 8] = min8(min8(m4_q[(pol*16 + k)*8 +: 8], m4_q[(pol*16 + ((k + 4) % 16))*8 +: 8]),
                                         diff2_q[(pol*16 + ((k + 8) % 16))*8 +: 8]);
      end
    end
  end

  // Stage 4: the 32 arc minima reduced to 4 partial maxima (three comparator levels).
  // Stage 5: the last two levels, the threshold compare and the minus one. One 32-way tree in a single stage
  // was 15 LUT levels deep (scripts/synth --depth); split 3 + 2 it no longer sets the critical path.
  logic [16*8-1:0] max16;
  logic [8*8-1:0]  max8s;
  logic [4*8-1:0]  max4_d, max4_q;
  always_comb begin
    for (int k = 0; k < 16; k++) max16[k*8 +: 8] = max8(m9_q[(2*k)*8 +: 8], m9_q[(2*k + 1)*8 +: 8]);
    for (int k = 0; k < 8; k++) max8s[k*8 +: 8] = max8(max16[(2*k)*8 +: 8], max16[(2*k + 1)*8 +: 8]);
    for (int k = 0; k < 4; k++) max4_d[k*8 +: 8] = max8(max8s[(2*k)*8 +: 8], max8s[(2*k + 1)*8 +: 8]);
  end

  logic [7:0] strength, score_q;
  assign strength = max8(max8(max4_q[7:0], max4_q[15:8]), max8(max4_q[23:16], max4_q[31:24]));

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      diff_q  <= diff_d;
      m4_q    <= m4_d;
      diff2_q <= diff_q;
      m9_q    <= m9_d;
      max4_q  <= max4_d;
      valid_q <= {valid_q[2:0], valid_i};
      score_q <= (valid_q[3] && strength > threshold_i) ? strength - 8'd1 : 8'd0;
    end
  end

  assign score_o = score_q;

endmodule
