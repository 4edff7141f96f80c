// orb_harris: the exact integer Harris score of one keypoint from its 9x9 raw patch in the patch buffer
// (docs/kernels/orb.md section 3): H = 25(ab - c^2) - (a + b)^2 with a = sum Ix^2, b = sum Iy^2, c = sum Ix Iy over
// the 7x7 window and OpenCV's 3x3 Sobel gradients.
//
// Patch row r (0..8) is buffer words {slot, 6r} and {slot, 6r + 1}, read in one cycle from the two buffer copies;
// pixel column c (0..8) is byte off + c of those 16 bytes. One gradient position per clock: for each centre row
// (1..7) three row registers are loaded into column shift registers that slide one pixel per clock across the 7
// centre columns, while the next row is read. 49 positions + row loads + 5 cycles on a shared 28x28 multiplier for
// the final combination: about 64 cycles per keypoint, against 18 memory beats; one position per clock keeps the
// engine to three small multipliers (Harris runs on the 2N candidates, still well inside the describe budget).
module orb_harris (
  input  logic        clk_i,
  input  logic        rst_i,
  input  logic        start_i,   // take slot_i / off_i (engine idle)
  input  logic        slot_i,
  input  logic [2:0]  off_i,     // (x - 4) & 7
  output logic        busy_o,
  // buffer read ports (copy A: word 0 of the row, copy B: word 1)
  output logic        re_o,
  output logic [8:0]  raddr_a_o,
  output logic [8:0]  raddr_b_o,
  input  logic [63:0] rdata_a_i,
  input  logic [63:0] rdata_b_i,
  // result
  output logic        done_o,    // one cycle; score_o holds until the next start
  output logic [63:0] score_o
);

  typedef enum logic [2:0] {HIdle, HLoad, HCols, HFlush, HMul} state_e;
  state_e state_q;

  logic        slot_q;
  logic [2:0]  off_q;
  logic [3:0]  rd_row_q;        // next patch row to read
  logic        rd_pending_q;    // a read was issued last cycle: its data arrives now
  logic [1:0]  loaded_q;        // rows loaded during HLoad
  logic [2:0]  centre_q;        // centre row 1..7
  logic [2:0]  col_q;           // centre column index 0..6
  logic [71:0] row0_q, row1_q, row2_q;   // rows centre-1 .. centre+1 (9 pixels each, pixel c at [8c +: 8])
  logic [71:0] sh0_q, sh1_q, sh2_q;      // column shift registers

  // Row extraction: 9 pixels from the 16 bytes of the two words.
  logic [127:0] both;
  logic [71:0]  row_pixels;
  assign both = {rdata_b_i, rdata_a_i};
  assign row_pixels = 72'(both >> {off_q, 3'b000});

  logic issue;
  assign issue = (state_q == HLoad && rd_row_q <= 4'd2) ||
                 (state_q == HCols && col_q == 3'd0 && rd_row_q <= 4'd8);
  assign re_o = issue;
  logic [7:0] row_word;  // 6 * row: word 0 of the row
  assign row_word = {2'b00, rd_row_q, 2'b00} + {3'b000, rd_row_q, 1'b0};
  assign raddr_a_o = {slot_q, row_word};
  assign raddr_b_o = {slot_q, row_word + 8'd1};

  // Gradient at the window held in bytes 0..2 of the shift registers (top, middle, bottom rows).
  logic signed [11:0] ix, iy;
  logic cols_active;
  assign cols_active = state_q == HCols;
  always_comb begin
    logic signed [11:0] t0, t1, t2, m0, m2, b0, b1, b2;
    t0 = $signed({4'b0, sh0_q[7:0]});
    t1 = $signed({4'b0, sh0_q[15:8]});
    t2 = $signed({4'b0, sh0_q[23:16]});
    m0 = $signed({4'b0, sh1_q[7:0]});
    m2 = $signed({4'b0, sh1_q[23:16]});
    b0 = $signed({4'b0, sh2_q[7:0]});
    b1 = $signed({4'b0, sh2_q[15:8]});
    b2 = $signed({4'b0, sh2_q[23:16]});
    ix = ((m2 - m0) <<< 1) + (t2 - t0) + (b2 - b0);
    iy = ((b1 - t1) <<< 1) + (b0 - t0) + (b2 - t2);
  end

  // Products and sums (pipelined two stages behind the window).
  logic               g_valid_q, p_valid_q;
  logic signed [11:0] ix_q, iy_q;
  logic signed [23:0] xx_q, yy_q, xy_q;
  logic signed [31:0] a_q, b_q, c_q;

  // Final combination on one shared, registered multiplier: ab, c^2, (a + b)^2 in three consecutive cycles, then
  // 25 (ab - c^2) and the difference in two more register stages (each step one DSP cascade or one 64-bit add
  // chain between flip-flops).
  logic [2:0]         mul_step_q;
  logic signed [27:0] sum_q, mul_x, mul_y;
  logic signed [55:0] mul_p_q;
  logic signed [63:0] ab_q, cc_q, ss_q, det25_q, det;
  logic               done_q;
  logic [63:0]        score_q;

  always_comb begin
    unique case (mul_step_q)
      3'd0: begin mul_x = 28'(a_q); mul_y = 28'(b_q); end
      3'd1: begin mul_x = 28'(c_q); mul_y = 28'(c_q); end
      default: begin mul_x = sum_q; mul_y = sum_q; end
    endcase
    det = ab_q - cc_q;
  end

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      state_q <= HIdle;
      slot_q <= 1'b0;
      off_q <= '0;
      rd_row_q <= '0;
      rd_pending_q <= 1'b0;
      loaded_q <= '0;
      centre_q <= '0;
      col_q <= '0;
      row0_q <= '0;
      row1_q <= '0;
      row2_q <= '0;
      sh0_q <= '0;
      sh1_q <= '0;
      sh2_q <= '0;
      g_valid_q <= 1'b0;
      p_valid_q <= 1'b0;
      ix_q <= '0;
      iy_q <= '0;
      xx_q <= '0;
      yy_q <= '0;
      xy_q <= '0;
      a_q <= '0;
      b_q <= '0;
      c_q <= '0;
      mul_step_q <= '0;
      sum_q <= '0;
      mul_p_q <= '0;
      ab_q <= '0;
      cc_q <= '0;
      ss_q <= '0;
      det25_q <= '0;
      done_q <= 1'b0;
      score_q <= '0;
    end else begin
      done_q <= 1'b0;
      rd_pending_q <= issue;
      if (issue) rd_row_q <= rd_row_q + 4'd1;
      // Read data shifts into the row registers (newest at row2).
      if (rd_pending_q) begin
        row0_q <= row1_q;
        row1_q <= row2_q;
        row2_q <= row_pixels;
      end

      // Gradient / product / accumulate pipeline.
      g_valid_q <= cols_active;
      ix_q <= ix;
      iy_q <= iy;
      p_valid_q <= g_valid_q;
      xx_q <= 24'(ix_q * ix_q);
      yy_q <= 24'(iy_q * iy_q);
      xy_q <= 24'(ix_q * iy_q);
      if (p_valid_q) begin
        a_q <= a_q + 32'(xx_q);
        b_q <= b_q + 32'(yy_q);
        c_q <= c_q + 32'(xy_q);
      end

      unique case (state_q)
        HIdle: begin
          if (start_i) begin
            state_q <= HLoad;
            slot_q <= slot_i;
            off_q <= off_i;
            rd_row_q <= '0;
            loaded_q <= '0;
            centre_q <= 3'd1;
            a_q <= '0;
            b_q <= '0;
            c_q <= '0;
          end
        end
        HLoad: begin
          // Rows 0, 1, 2 are read on three consecutive cycles; the window starts once row 2 is in.
          if (rd_pending_q) loaded_q <= loaded_q + 2'd1;
          if (rd_pending_q && loaded_q == 2'd2) begin
            state_q <= HCols;
            col_q <= '0;
            sh0_q <= row1_q;
            sh1_q <= row2_q;
            sh2_q <= row_pixels;
          end
        end
        HCols: begin
          sh0_q <= sh0_q >> 8;
          sh1_q <= sh1_q >> 8;
          sh2_q <= sh2_q >> 8;
          col_q <= col_q + 3'd1;
          if (col_q == 3'd6) begin
            if (centre_q == 3'd7) begin
              state_q <= HFlush;
            end else begin
              // The next row was read at column 0 and has arrived: rows centre .. centre+2.
              centre_q <= centre_q + 3'd1;
              col_q <= '0;
              sh0_q <= row0_q;
              sh1_q <= row1_q;
              sh2_q <= row2_q;
            end
          end
        end
        HFlush: begin
          // Wait for the last products to reach the sums.
          if (!g_valid_q && !p_valid_q) begin
            state_q <= HMul;
            mul_step_q <= '0;
            sum_q <= 28'(a_q + b_q);
          end
        end
        HMul: begin
          // step k multiplies operand pair k (k < 3); its product is in mul_p_q at step k + 1.
          mul_step_q <= mul_step_q + 3'd1;
          mul_p_q <= 56'(mul_x * mul_y);
          if (mul_step_q == 3'd1) ab_q <= 64'(mul_p_q);
          if (mul_step_q == 3'd2) cc_q <= 64'(mul_p_q);
          if (mul_step_q == 3'd3) begin
            ss_q <= 64'(mul_p_q);
            det25_q <= (det <<< 4) + (det <<< 3) + det;
          end
          if (mul_step_q == 3'd4) begin
            score_q <= det25_q - ss_q;
            done_q <= 1'b1;
            state_q <= HIdle;
          end
        end
        default: state_q <= HIdle;
      endcase
    end
  end

  assign busy_o = state_q != HIdle;
  assign done_o = done_q;
  assign score_o = score_q;

endmodule
