// The 7x7 descriptor blur of one level (docs/kernels/orb.md section 6) on orb_level's raster pipeline.
//
// The kernel is separable and the arithmetic exact (no rounding before the final (v + 2^15) >> 16), so the
// vertical pass can go first: it reads the 7-line column the FAST line buffer already provides, and only one
// 7-entry shift register of 16-bit column sums is added. Reflect-101 borders become tap selections: a vertical
// tap picks another line of the column, a horizontal tap another entry of the shift register. Both selections
// are computed one step ahead from the raster position and registered, keeping them off the adder path.
//
// Timing (linear raster, line wrap ignored as in fast_core): the column of raster position t is on col_i one step
// after t is on x_i/y_i; the blurred pixel of raster position t - 3w - 3 comes out 4 steps after t. Output row yo
// is produced while input row yo + 3 streams, so the caller runs 3 lines + 3 pixels + 4 steps of flush.
module orb_blur7 (
  input  logic        clk_i,
  input  logic        en_i,
  input  logic [11:0] w_i,        // level size, >= 7
  input  logic [12:0] h_i,
  // stage 0: raster position of the step
  input  logic [11:0] x_i,
  input  logic [12:0] y_i,
  // stage 1: column of that position, element j = the pixel j lines above
  input  logic [7*8-1:0] col_i,
  // stage 4: the blurred pixel
  output logic        valid_o,
  output logic [7:0]  pixel_o,
  output logic        eol_o
);

  // ---------------------------------------------------------------- stage 0 -> 1: vertical tap selection
  // Output row yo = y - 3; tap d (0..6 for offsets -3..3) reads row r = reflect101(yo + d - 3), which is
  // j = y - r lines above the newest: 6 - d inside, 2y + d - 6 where the tap crosses the top (y + d < 6) and
  // 2(y - h) + d - 4 where it crosses the bottom (y + d > h + 5). Only small numbers near the borders: one
  // 13-bit difference y - h and 3-4 bit arithmetic per tap.
  logic [7*3-1:0] vsel_d, vsel_q;
  logic           vval_d, vval_q;
  logic [11:0]    x1_q;
  logic [13:0]    ymh;  // y - h, two's complement
  assign ymh = {1'b0, y_i} - {1'b0, h_i};
  always_comb begin
    vsel_d = '0;
    for (int d = 0; d < 7; d++) begin
      if ({1'b0, y_i} + 14'(d) < 14'd6) begin
        vsel_d[3*d +: 3] = 3'({y_i[1:0], 1'b0} + 3'(d) - 3'd6);
      end else if ($signed(ymh) + $signed(14'(d)) > 14'sd5) begin
        vsel_d[3*d +: 3] = 3'({ymh[1:0], 1'b0} + 3'(d) - 3'd4);
      end else begin
        vsel_d[3*d +: 3] = 3'(6 - d);
      end
    end
  end
  assign vval_d = y_i >= 13'd3 && y_i < h_i + 13'd3;

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      vsel_q <= vsel_d;
      vval_q <= vval_d;
      x1_q   <= x_i;
    end
  end

  // ---------------------------------------------------------------- stage 1 -> 2: vertical sum (Q8)
  logic [7:0] a [7];
  always_comb begin
    for (int d = 0; d < 7; d++) a[d] = col_i[8*vsel_q[3*d +: 3] +: 8];
  end
  logic [15:0] vsum;
  assign vsum = Taps(a[0], a[1], a[2], a[3], a[4], a[5], a[6]);

  // [18, 34, 48, 56, 48, 34, 18] as shifts and adds on the symmetric pairs (no multiplier needed).
  function automatic logic [15:0] Taps(logic [7:0] p0, logic [7:0] p1, logic [7:0] p2, logic [7:0] p3,
                                       logic [7:0] p4, logic [7:0] p5, logic [7:0] p6);
    logic [8:0] s0, s1, s2;
    s0 = {1'b0, p0} + {1'b0, p6};
    s1 = {1'b0, p1} + {1'b0, p5};
    s2 = {1'b0, p2} + {1'b0, p4};
    Taps = ({3'b0, s0, 4'b0} + {6'b0, s0, 1'b0})          // 18 = 16 + 2
         + ({2'b0, s1, 5'b0} + {6'b0, s1, 1'b0})          // 34 = 32 + 2
         + ({2'b0, s2, 5'b0} + {3'b0, s2, 4'b0})          // 48 = 32 + 16
         + ({2'b0, p3, 6'b0} - {5'b0, p3, 3'b0});         // 56 = 64 - 8
  endfunction

  logic [15:0] vs_q;
  logic        vv_q;
  logic [11:0] x2_q;
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      vs_q <= vsum;
      vv_q <= vval_q;
      x2_q <= x1_q;
    end
  end

  // ---------------------------------------------------------------- stage 2 -> 3: horizontal window
  // Slot s holds raster position p - s; the output pixel is slot 3's (column xo). Tap d reads column
  // c = reflect101(xo + d - 3), i.e. slot 3 + xo - c. The selection is computed from the column about to enter
  // slot 3 (slot 2 before the shift).
  logic [7*16-1:0] hwin_q;
  logic [3:0]      hv_q;
  logic [4*12-1:0] hx_q;
  logic [7*3-1:0]  hsel_d, hsel_q;
  // Tap d: slot 6 - d inside, 2xo + d where it crosses the left border (xo + d < 3), 2(xo - w) + d + 2 where it
  // crosses the right one (xo + d > w + 2).
  logic [11:0] xo;
  logic [12:0] xmw;  // xo - w, two's complement
  assign xo  = hx_q[2*12 +: 12];
  assign xmw = {1'b0, xo} - {1'b0, w_i};
  always_comb begin
    hsel_d = '0;
    for (int d = 0; d < 7; d++) begin
      if ({1'b0, xo} + 13'(d) < 13'd3) begin
        hsel_d[3*d +: 3] = 3'({xo[1:0], 1'b0} + 3'(d));
      end else if ($signed(xmw) + $signed(13'(d)) > 13'sd2) begin
        hsel_d[3*d +: 3] = 3'({xmw[1:0], 1'b0} + 3'(d) + 3'd2);
      end else begin
        hsel_d[3*d +: 3] = 3'(6 - d);
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      hwin_q <= {hwin_q[6*16-1:0], vs_q};
      hv_q   <= {hv_q[2:0], vv_q};
      hx_q   <= {hx_q[3*12-1:0], x2_q};
      hsel_q <= hsel_d;
    end
  end

  // ---------------------------------------------------------------- stage 3 -> 4: horizontal sum (Q16), round
  logic [15:0] b [7];
  always_comb begin
    for (int d = 0; d < 7; d++) b[d] = hwin_q[16*hsel_q[3*d +: 3] +: 16];
  end
  logic [16:0] t0, t1, t2;
  logic [23:0] hsum;
  assign t0 = {1'b0, b[0]} + {1'b0, b[6]};
  assign t1 = {1'b0, b[1]} + {1'b0, b[5]};
  assign t2 = {1'b0, b[2]} + {1'b0, b[4]};
  assign hsum = ({3'b0, t0, 4'b0} + {6'b0, t0, 1'b0})
              + ({2'b0, t1, 5'b0} + {6'b0, t1, 1'b0})
              + ({2'b0, t2, 5'b0} + {3'b0, t2, 4'b0})
              + ({2'b0, b[3], 6'b0} - {5'b0, b[3], 3'b0});

  logic       valid_q, eol_q;
  logic [7:0] pixel_q;
  logic [24:0] rounded;
  assign rounded = {1'b0, hsum} + 25'd32768;
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      valid_q <= hv_q[3];
      pixel_q <= rounded[23:16];
      eol_q   <= hx_q[3*12 +: 12] == w_i - 12'd1;
    end
  end

  assign valid_o = valid_q;
  assign pixel_o = pixel_q;
  assign eol_o   = eol_q;

  logic unused_round;
  assign unused_round = ^{rounded[24], rounded[15:0]};

endmodule
