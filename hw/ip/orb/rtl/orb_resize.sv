// INTER_LINEAR_EXACT resize of one level to the next (docs/kernels/orb.md section 1) on orb_level's raster
// pipeline, for a downscale (every output row / column reads two source samples that arrive in order).
//
// The host's axis tables ({weight1[24:16], index0[15:0]} per output column, then per output row) are loaded into
// two block RAMs before the pass and checked. Each entry is stored as the source index at which its output can be
// formed, e = min(index0 + 1, src - 1), with a flag for the clamped case (both taps = sample e). With e strictly
// increasing, at most one output column is formed per source pixel and one output row per source row: the
// horizontal pass forms h[xd] when source column e(xd) streams past (previous and current pixel are the taps),
// writes it to a one-row buffer and, on source rows e(yd), combines it with the buffered h[xd] of the row above.
// Both passes use one multiplier each: a + (b - a) * w1 instead of a * w0 + b * w1.
module orb_resize #(
  parameter int unsigned MAX_WIDTH  = 2048,
  parameter int unsigned MAX_HEIGHT = 2048,
  localparam int unsigned XW = $clog2(MAX_WIDTH),
  localparam int unsigned YW = $clog2(MAX_HEIGHT)
) (
  input  logic        clk_i,
  input  logic        rst_i,
  input  logic        clear_i,      // start of a run: sizes valid from here
  input  logic [11:0] w_i,          // source size
  input  logic [12:0] h_i,
  input  logic [11:0] nw_i,         // output size; 0 = off
  input  logic [11:0] nh_i,
  // coefficient words, columns first (next_width words), then rows (next_height words)
  input  logic        coef_valid_i,
  input  logic [31:0] coef_i,
  output logic        bad_coef_o,   // sticky until clear_i
  // stage 0 of the pass: a source pixel step
  input  logic        en_i,
  input  logic        pix_i,        // this step carries a source pixel
  input  logic [11:0] x_i,
  input  logic [12:0] y_i,
  input  logic [7:0]  pixel_i,
  // stage 3: a next-level pixel
  output logic        valid_o,
  output logic [7:0]  pixel_o,
  output logic        eol_o
);

  // Table entry: {same[21], weight1[20:12], e[11:0]}.
  localparam int unsigned EntW = 22;

  // ---------------------------------------------------------------- table load and check
  logic [12:0] load_k_q;       // words taken so far
  logic [12:0] prev_e_q;       // e of the previous word of the same axis, or -1 (all ones) at an axis start
  logic        bad_q;
  logic        load_is_col;
  logic [15:0] i0;
  logic [8:0]  w1;
  logic [12:0] src, e13;
  logic        same, word_bad;
  logic [EntW-1:0] entry;
  assign load_is_col = load_k_q < 13'(nw_i);
  assign i0  = coef_i[15:0];
  assign w1  = coef_i[24:16];
  assign src = load_is_col ? {1'b0, w_i} : h_i;
  assign same = 13'(i0) == src - 13'd1;
  assign e13  = same ? 13'(i0) : 13'(i0) + 13'd1;
  logic axis_start;
  assign axis_start = load_k_q == '0 || load_k_q == 13'(nw_i);
  assign word_bad = coef_i[31:25] != '0 || 16'(src) <= i0 || w1 > 9'd256 || (same && w1 != '0) ||
                    (!axis_start && e13 <= prev_e_q);
  assign entry = {same, w1, e13[11:0]};

  logic [EntW-1:0] col0_q;
  always_ff @(posedge clk_i) begin
    if (rst_i || clear_i) begin
      load_k_q <= '0;
      prev_e_q <= '1;
      bad_q    <= 1'b0;
      col0_q   <= '0;
    end else if (coef_valid_i) begin
      load_k_q <= load_k_q + 13'd1;
      prev_e_q <= e13;
      if (word_bad) bad_q <= 1'b1;
      if (load_k_q == '0) col0_q <= entry;
    end
  end
  assign bad_coef_o = bad_q;

  // ---------------------------------------------------------------- column pointer (stage 0)
  logic [XW:0]     xd_q, xd_d;
  logic [EntW-1:0] cur_c_q, col_rd;
  logic            col_emit, row_end;
  assign row_end  = en_i && pix_i && x_i == w_i - 12'd1;
  assign col_emit = en_i && pix_i && xd_q < (XW+1)'(nw_i) && x_i == cur_c_q[11:0];
  always_comb begin
    xd_d = xd_q;
    if (row_end) xd_d = '0;
    else if (col_emit) xd_d = xd_q + 1'b1;
  end

  // The RAM output always shows entry xd + 1 of the pointer's current value: its read address is the next
  // pointer + 1, so one step may consume it and the following step finds the next one.
  logic [XW-1:0] col_raddr;
  assign col_raddr = XW'(xd_d + 1'b1);
  orb_sdp_ram #(.DEPTH(MAX_WIDTH), .DW(EntW)) u_col_table (
    .clk_i,
    .we_i    (coef_valid_i && load_is_col),
    .waddr_i (XW'(load_k_q)),
    .wdata_i (entry),
    .re_i    (1'b1),
    .raddr_i (col_raddr),
    .rdata_o (col_rd)
  );

  // ---------------------------------------------------------------- row pointer (stage 0)
  logic [YW:0]     yd_q;
  logic [EntW-1:0] cur_r_q, row_rd;
  logic            row_emit;  // this source row forms output row yd
  assign row_emit = yd_q < (YW+1)'(nh_i) && y_i[11:0] == cur_r_q[11:0];
  logic [12:0] row_waddr;
  assign row_waddr = load_k_q - 13'(nw_i);
  orb_sdp_ram #(.DEPTH(MAX_HEIGHT), .DW(EntW)) u_row_table (
    .clk_i,
    .we_i    (coef_valid_i && !load_is_col),
    .waddr_i (YW'(row_waddr)),
    .wdata_i (entry),
    .re_i    (1'b1),
    .raddr_i (YW'(yd_q + 1'b1)),
    .rdata_o (row_rd)
  );

  logic [7:0] prev_pix_q;
  always_ff @(posedge clk_i) begin
    if (rst_i || clear_i) begin
      xd_q    <= '0;
      yd_q    <= '0;
      cur_c_q <= '0;
      cur_r_q <= '0;
      prev_pix_q <= '0;
    end else if (coef_valid_i) begin
      // During the load the first entries become the pointers' current ones.
      cur_c_q <= load_k_q == '0 ? entry : cur_c_q;
      cur_r_q <= load_k_q == 13'(nw_i) ? entry : cur_r_q;
    end else begin
      xd_q <= xd_d;
      if (row_end) cur_c_q <= col0_q;
      else if (col_emit) cur_c_q <= col_rd;
      if (row_end && row_emit) begin
        yd_q    <= yd_q + 1'b1;
        cur_r_q <= row_rd;
      end
      if (en_i && pix_i) prev_pix_q <= pixel_i;
    end
  end

  // ---------------------------------------------------------------- horizontal tap (stage 0 -> 1)
  logic [7:0]  ha;
  logic signed [9:0]  hdiff;
  logic signed [18:0] hprod;
  logic [15:0] hval;
  assign ha    = cur_c_q[21] ? pixel_i : prev_pix_q;
  assign hdiff = $signed({2'b0, pixel_i}) - $signed({2'b0, ha});
  assign hprod = hdiff * $signed({1'b0, cur_c_q[20:12]});
  assign hval  = 16'($signed({3'b0, ha, 8'b0}) + hprod);

  logic        hv1_q, re1_q, eol1_q, same1_q;
  logic [8:0]  w1y1_q;
  logic [15:0] h1_q;
  logic [XW-1:0] xd1_q;
  always_ff @(posedge clk_i) begin
    if (rst_i || clear_i) begin
      hv1_q <= 1'b0;
    end else if (en_i) begin
      hv1_q <= col_emit;
    end
  end
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      h1_q    <= hval;
      xd1_q   <= XW'(xd_q);
      re1_q   <= row_emit;
      same1_q <= cur_r_q[21];
      w1y1_q  <= cur_r_q[20:12];
      eol1_q  <= xd_q == (XW+1)'(nw_i) - 1'b1;
    end
  end

  // ---------------------------------------------------------------- row buffer (stage 1 -> 2)
  logic [15:0] above;
  logic        hv2_q, re2_q, eol2_q, same2_q;
  logic [8:0]  w1y2_q;
  logic [15:0] h2_q;
  logic [XW-1:0] xd2_q;
  orb_sdp_ram #(.DEPTH(MAX_WIDTH), .DW(16)) u_row_buffer (
    .clk_i,
    .we_i    (en_i && hv2_q),
    .waddr_i (xd2_q),
    .wdata_i (h2_q),
    .re_i    (en_i),
    .raddr_i (xd1_q),
    .rdata_o (above)
  );
  always_ff @(posedge clk_i) begin
    if (rst_i || clear_i) begin
      hv2_q <= 1'b0;
    end else if (en_i) begin
      hv2_q <= hv1_q;
    end
  end
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      h2_q    <= h1_q;
      xd2_q   <= xd1_q;
      re2_q   <= re1_q;
      same2_q <= same1_q;
      w1y2_q  <= w1y1_q;
      eol2_q  <= eol1_q;
    end
  end

  // ---------------------------------------------------------------- vertical tap and rounding (stage 2 -> 3)
  logic [15:0] va;
  logic signed [17:0] vdiff;
  logic signed [27:0] vprod;
  logic [24:0] vsum;
  assign va    = same2_q ? h2_q : above;
  assign vdiff = $signed({2'b0, h2_q}) - $signed({2'b0, va});
  assign vprod = vdiff * $signed({1'b0, w1y2_q});
  assign vsum  = 25'($signed({4'b0, va, 8'b0}) + vprod + 28'sd32768);

  logic       valid_q, eol_q;
  logic [7:0] pixel_q;
  always_ff @(posedge clk_i) begin
    if (rst_i || clear_i) begin
      valid_q <= 1'b0;
      pixel_q <= '0;
      eol_q   <= 1'b0;
    end else if (en_i) begin
      valid_q <= hv2_q && re2_q;
      pixel_q <= vsum[23:16];
      eol_q   <= eol2_q;
    end
  end
  assign valid_o = valid_q;
  assign pixel_o = pixel_q;
  assign eol_o   = eol_q;

  logic unused;
  assign unused = ^{vsum[24], vsum[15:0], h_i[12], y_i[12], load_k_q[12], row_waddr[12:YW]};

endmodule
