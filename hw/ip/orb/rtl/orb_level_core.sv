// orb_level core: one streaming pass over pyramid level k (docs/kernels/orb.md, "Hardware").
//
//   memory --AR/R--> orb_axi_reader --> pixel unpack --> raster pipeline --+--> FAST score + NMS + edge --> corners
//                                                        (one raster step   +--> orb_blur7 ------------------> blur
//                                                         per clock)        +--> orb_resize -----------------> next
//   corners / blur / next --> orb_packer --> orb_row_writer (x3) --> orb_axi_write_mux --AW/W/B--> memory
//
// Run: check the arguments (bad_size / bad_align end the run at once); if next_width > 0 read the coefficient
// words into orb_resize's tables (a bad table ends the run with bad_size before any pixel is read); then the pass:
// width*height pixel steps and 3 lines + 3 + Drain flush steps (the blur is the last stage to finish, see
// orb_blur7); flush the corner packer; wait for every write response.
//
// The raster pipeline is the FAST core's (hw/ip/fast/rtl/fast_core.sv): every structure advances by one raster
// position per step with line wrap ignored, FAST + NMS is the FAST IP's fast_stage (whose pixel column also feeds
// the blur), and all stages share one `step` enable, so a missing pixel or a full output FIFO freezes the whole
// pipeline and nothing is lost or duplicated. The step waits only when a word is due at an output whose FIFO is full.
`include "prim_axi_ports.svh"

module orb_level_core #(
  parameter int unsigned MAX_WIDTH  = orb_level_reg_pkg::MaxWidthDefault,
  parameter int unsigned MAX_HEIGHT = orb_level_reg_pkg::MaxHeightDefault
) (
  `PRIM_AP_CTRL_PORTS,  // clock, synchronous reset, ap_ctrl_hs handshake
  // arguments (sampled at start)
  input  logic [31:0] src_addr_i,
  input  logic [31:0] src_stride_i,
  input  logic [31:0] width_i,
  input  logic [31:0] height_i,
  input  logic [31:0] threshold_i,
  input  logic [31:0] edge_i,
  input  logic [31:0] corner_addr_i,
  input  logic [31:0] corner_capacity_i,
  input  logic [31:0] blur_addr_i,
  input  logic [31:0] blur_stride_i,
  input  logic [31:0] next_addr_i,
  input  logic [31:0] next_stride_i,
  input  logic [31:0] next_width_i,
  input  logic [31:0] next_height_i,
  input  logic [31:0] coef_addr_i,
  // results (valid with done_o)
  output logic [31:0] corner_count_o,
  output logic [31:0] status_o,
  output logic [31:0] cycles_o,
  // AXI4 master (64-bit, 32-bit address)
  `PRIM_AXI_M_PORTS
);

  localparam logic [31:0] StatusBadSize  = orb_level_reg_pkg::StatusBadSize;
  localparam logic [31:0] StatusOverflow = orb_level_reg_pkg::StatusOverflow;
  localparam logic [31:0] StatusAxiError = orb_level_reg_pkg::StatusAxiError;
  localparam logic [31:0] StatusBadAlign = orb_level_reg_pkg::StatusBadAlign;
  localparam int unsigned MinSize  = orb_level_reg_pkg::MinSize;
  localparam int unsigned Drain    = 8;   // steps after the last blur input: blur depth 4 + packer push + margin

  typedef enum logic [2:0] {StIdle, StCoefStart, StCoef, StPassStart, StPass, StFlush, StDrain, StDone} state_e;
  state_e state_q;

  // ---------------------------------------------------------------- argument check (combinational on the inputs)
  logic [31:0] arg_err;
  logic        resize_on;
  assign resize_on = next_width_i != '0;
  always_comb begin
    arg_err = '0;
    if (width_i < 32'(MinSize) || width_i > 32'(MAX_WIDTH) || height_i < 32'(MinSize) ||
        height_i > 32'(MAX_HEIGHT) || threshold_i > 32'(orb_level_reg_pkg::MaxThreshold) || edge_i > 32'(orb_level_reg_pkg::MaxEdge) ||
        src_stride_i < width_i || blur_stride_i < width_i) begin
      arg_err |= StatusBadSize;
    end
    if (resize_on && (next_width_i > width_i || next_height_i == '0 || next_height_i > height_i ||
                      next_stride_i < next_width_i)) begin
      arg_err |= StatusBadSize;
    end
    if (src_addr_i[2:0] != '0 || src_stride_i[2:0] != '0 || corner_addr_i[2:0] != '0 ||
        blur_addr_i[2:0] != '0 || blur_stride_i[2:0] != '0 ||
        (resize_on && (next_addr_i[2:0] != '0 || next_stride_i[2:0] != '0 || coef_addr_i[2:0] != '0))) begin
      arg_err |= StatusBadAlign;
    end
  end

  // ---------------------------------------------------------------- run registers
  logic [11:0] w_q, nw_q, nh_q, wm1_q;
  logic [12:0] h_q;
  logic [7:0]  t_q;
  logic [12:0] xlo_q, xhi_q, ylo_q, yhi_q;  // corner window [lo, hi)
  logic [31:0] cap_q, count_q, status_q, cycles_q;
  logic [12:0] coef_words_q;                 // coefficient words still to take
  logic        coef_half_q;                  // next word is the high half of the reader's head beat

  // ---------------------------------------------------------------- read engine
  logic        rd_start, rd_busy, rd_err, rd_valid, rd_pop;
  logic [31:0] rd_base, rd_stride;
  logic [12:0] rd_row_words, rd_rows;
  logic [63:0] rd_data;
  orb_axi_reader #(.FIFO_DEPTH(64)) u_reader (
    .clk_i,
    .rst_i,
    .start_i     (rd_start),
    .base_i      (rd_base),
    .stride_i    (rd_stride),
    .row_words_i (rd_row_words),
    .rows_i      (rd_rows),
    .busy_o      (rd_busy),
    .err_o       (rd_err),
    .araddr_o (m_araddr_o),
    .arlen_o (m_arlen_o),
    .arvalid_o (m_arvalid_o),
    .arready_i (m_arready_i),
    .rdata_i (m_rdata_i),
    .rresp_i (m_rresp_i),
    .rvalid_i (m_rvalid_i),
    .rready_o (m_rready_o),
    .data_o      (rd_data),
    .valid_o     (rd_valid),
    .pop_i       (rd_pop)
  );
  logic [12:0] total_coef_words;
  assign total_coef_words = 13'(next_width_i[11:0]) + 13'(next_height_i[11:0]);
  assign rd_start     = state_q == StCoefStart || state_q == StPassStart;
  assign rd_base      = state_q == StCoefStart ? coef_addr_i : src_addr_i;
  assign rd_stride    = src_stride_i;
  assign rd_row_words = state_q == StCoefStart ? 13'((32'(coef_words_q) + 32'd1) >> 1)
                                               : 13'((32'(w_q) + 32'd7) >> 3);
  assign rd_rows      = state_q == StCoefStart ? 13'd1 : h_q;

  // ---------------------------------------------------------------- coefficient words into orb_resize
  logic        coef_valid;
  logic [31:0] coef_word;
  assign coef_valid = state_q == StCoef && rd_valid && coef_words_q != '0;
  assign coef_word  = coef_half_q ? rd_data[63:32] : rd_data[31:0];

  // ---------------------------------------------------------------- raster position and step
  logic [11:0] x_q;
  logic [12:0] y_q;
  logic        in_pixels_q;
  logic [12:0] flush_left_q;    // flush steps after the last pixel
  logic        step, stall;
  logic        pix_pop_word;

  logic [7:0] pixel;
  assign pixel = in_pixels_q ? rd_data[8*x_q[2:0] +: 8] : 8'd0;
  assign step  = state_q == StPass && (!in_pixels_q || rd_valid) && !stall;
  assign pix_pop_word = step && in_pixels_q && (x_q[2:0] == 3'd7 || x_q == wm1_q);
  assign rd_pop = pix_pop_word || (coef_valid && (coef_half_q || coef_words_q == 13'd1));

  // ---------------------------------------------------------------- FAST + NMS (the FAST IP's fast_stage)
  logic [7*8-1:0] col;
  logic [11:0]    ccx, ccy;
  logic [7:0]     nms_centre;
  logic           nms_corner, corner, corner_kept;
  fast_stage #(.MAX_WIDTH(MAX_WIDTH)) u_fast (
    .clk_i,
    .rst_i,
    .clear_i     (state_q == StPassStart),
    .en_i        (step),
    .w_i         (w_q),
    .h_i         (h_q),
    .threshold_i (t_q),
    .x_i         (x_q),
    .y_i         (y_q),
    .pixel_i     (pixel),
    .col_o       (col),
    .corner_o    (nms_corner),
    .cx_o        (ccx),
    .cy_o        (ccy),
    .score_o     (nms_centre)
  );

  assign corner = nms_corner && 13'(ccx) >= xlo_q && 13'(ccx) < xhi_q && 13'(ccy) >= ylo_q && 13'(ccy) < yhi_q;
  assign corner_kept = corner && count_q < cap_q;

  // ---------------------------------------------------------------- blur and resize
  logic       blur_valid, blur_eol, next_valid, next_eol, bad_coef;
  logic [7:0] blur_pixel, next_pixel;
  orb_blur7 u_blur (
    .clk_i,
    .en_i    (step),
    .w_i     (w_q),
    .h_i     (h_q),
    .x_i     (x_q),
    .y_i     (y_q),
    .col_i   (col),
    .valid_o (blur_valid),
    .pixel_o (blur_pixel),
    .eol_o   (blur_eol)
  );

  orb_resize #(.MAX_WIDTH(MAX_WIDTH), .MAX_HEIGHT(MAX_HEIGHT)) u_resize (
    .clk_i,
    .rst_i,
    .clear_i      (state_q == StIdle),
    .w_i          (w_q),
    .h_i          (h_q),
    .nw_i         (nw_q),
    .nh_i         (nh_q),
    .coef_valid_i (coef_valid),
    .coef_i       (coef_word),
    .bad_coef_o   (bad_coef),
    .en_i         (step),
    .pix_i        (in_pixels_q),
    .x_i          (x_q),
    .y_i          (y_q),
    .pixel_i      (pixel),
    .valid_o      (next_valid),
    .pixel_o      (next_pixel),
    .eol_o        (next_eol)
  );

  // ---------------------------------------------------------------- packers and writers
  logic [2:0]    pk_due, wr_full, wr_push, wr_empty, wr_req, wr_grant, wr_pop;
  logic [3*72-1:0] pk_word, wr_head;
  logic [3*32-1:0] wr_addr;
  logic [3*4-1:0]  wr_len;
  logic corner_flush;
  assign corner_flush = state_q == StFlush && !wr_full[0];

  orb_packer #(.EW(32)) u_pack_corners (
    .clk_i, .rst_i,
    .clear_i (state_q == StIdle),
    .en_i    (step),
    .valid_i (corner_kept),
    .elem_i  ({nms_centre, ccy, ccx}),
    .eol_i   (1'b0),
    .flush_i (corner_flush),
    .due_o   (pk_due[0]),
    .word_o  (pk_word[0*72 +: 72])
  );
  orb_packer #(.EW(8)) u_pack_blur (
    .clk_i, .rst_i,
    .clear_i (state_q == StIdle),
    .en_i    (step),
    .valid_i (blur_valid),
    .elem_i  (blur_pixel),
    .eol_i   (blur_eol),
    .flush_i (1'b0),
    .due_o   (pk_due[1]),
    .word_o  (pk_word[1*72 +: 72])
  );
  orb_packer #(.EW(8)) u_pack_next (
    .clk_i, .rst_i,
    .clear_i (state_q == StIdle),
    .en_i    (step),
    .valid_i (next_valid),
    .elem_i  (next_pixel),
    .eol_i   (next_eol),
    .flush_i (1'b0),
    .due_o   (pk_due[2]),
    .word_o  (pk_word[2*72 +: 72])
  );

  assign stall      = |(pk_due & wr_full);
  assign wr_push[0] = (step || corner_flush) && pk_due[0];
  assign wr_push[1] = step && pk_due[1];
  assign wr_push[2] = step && pk_due[2];

  logic [31:0] wr_base [3];
  logic [31:0] wr_stride [3];
  logic [12:0] wr_row_words [3];
  assign wr_base[0] = corner_addr_i;
  assign wr_base[1] = blur_addr_i;
  assign wr_base[2] = next_addr_i;
  assign wr_stride[0] = 32'd0;
  assign wr_stride[1] = blur_stride_i;
  assign wr_stride[2] = next_stride_i;
  assign wr_row_words[0] = '0;
  assign wr_row_words[1] = 13'((32'(w_q) + 32'd7) >> 3);
  assign wr_row_words[2] = 13'((32'(nw_q) + 32'd7) >> 3);

  logic corners_final;
  assign corners_final = state_q == StDrain;
  for (genvar i = 0; i < 3; i++) begin : g_writer
    orb_row_writer #(.FIFO_DEPTH(32)) u_writer (
      .clk_i, .rst_i,
      .start_i     (state_q == StPassStart),
      .base_i      (wr_base[i]),
      .stride_i    (wr_stride[i]),
      .row_words_i (wr_row_words[i]),
      .push_i      (wr_push[i]),
      .data_i      (pk_word[i*72 +: 72]),
      .full_o      (wr_full[i]),
      .final_i     (i == 0 ? corners_final : 1'b0),
      .req_o       (wr_req[i]),
      .req_addr_o  (wr_addr[i*32 +: 32]),
      .req_len_o   (wr_len[i*4 +: 4]),
      .grant_i     (wr_grant[i]),
      .pop_i       (wr_pop[i]),
      .head_o      (wr_head[i*72 +: 72]),
      .empty_o     (wr_empty[i])
    );
  end

  logic wm_idle, wm_err;
  orb_axi_write_mux #(.N(3)) u_write_mux (
    .clk_i, .rst_i,
    .clear_i    (state_q == StIdle && start_i),
    .req_i      (wr_req),
    .req_addr_i (wr_addr),
    .req_len_i  (wr_len),
    .grant_o    (wr_grant),
    .pop_o      (wr_pop),
    .head_i     (wr_head),
    .idle_o     (wm_idle),
    .err_o      (wm_err),
    .awaddr_o (m_awaddr_o),
    .awlen_o (m_awlen_o),
    .awvalid_o (m_awvalid_o),
    .awready_i (m_awready_i),
    .wdata_o (m_wdata_o),
    .wstrb_o (m_wstrb_o),
    .wlast_o (m_wlast_o),
    .wvalid_o (m_wvalid_o),
    .wready_i (m_wready_i),
    .bresp_i (m_bresp_i),
    .bvalid_i (m_bvalid_i),
    .bready_o (m_bready_o)
  );

  // ---------------------------------------------------------------- control
  assign done_o         = state_q == StDone;
  assign ready_o        = done_o;
  assign idle_o         = state_q == StIdle;
  assign corner_count_o = count_q;
  // The reader forgets its error when it restarts for the pass, so errors are collected every cycle.
  assign status_o       = status_q | (rd_err || wm_err ? StatusAxiError : '0);
  assign cycles_o       = cycles_q;

  // The burst length tells where a read burst ends; RLAST adds nothing.
  logic unused_rlast;
  assign unused_rlast = m_rlast_i;

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      state_q      <= StIdle;
      w_q          <= '0;
      h_q          <= '0;
      wm1_q        <= '0;
      nw_q         <= '0;
      nh_q         <= '0;
      t_q          <= '0;
      xlo_q        <= '0;
      xhi_q        <= '0;
      ylo_q        <= '0;
      yhi_q        <= '0;
      cap_q        <= '0;
      count_q      <= '0;
      status_q     <= '0;
      cycles_q     <= '0;
      coef_words_q <= '0;
      coef_half_q  <= 1'b0;
      x_q          <= '0;
      y_q          <= '0;
      in_pixels_q  <= 1'b0;
      flush_left_q <= '0;
    end else begin
      if (state_q != StIdle) begin
        cycles_q <= cycles_q + 32'd1;
        if (rd_err || wm_err) status_q <= status_q | StatusAxiError;
      end
      unique case (state_q)
        StIdle: begin
          if (start_i) begin
            w_q          <= width_i[11:0];
            h_q          <= height_i[12:0];
            wm1_q        <= width_i[11:0] - 12'd1;
            nw_q         <= next_width_i[11:0];
            nh_q         <= resize_on ? next_height_i[11:0] : 12'd0;
            t_q          <= threshold_i[7:0];
            xlo_q        <= edge_i[12:0];
            xhi_q        <= 13'(width_i[12:0] - edge_i[12:0]);
            ylo_q        <= edge_i[12:0];
            yhi_q        <= 13'(height_i[12:0] - edge_i[12:0]);
            cap_q        <= corner_capacity_i;
            count_q      <= '0;
            status_q     <= arg_err;
            cycles_q     <= 32'd1;
            coef_words_q <= total_coef_words;
            coef_half_q  <= 1'b0;
            if (arg_err != '0) state_q <= StDone;
            else if (resize_on) state_q <= StCoefStart;
            else state_q <= StPassStart;
          end
        end
        StCoefStart: state_q <= StCoef;
        StCoef: begin
          if (coef_valid) begin
            coef_words_q <= coef_words_q - 13'd1;
            coef_half_q  <= !coef_half_q;
          end
          if (coef_words_q == '0 && !rd_busy && !rd_valid) begin
            if (bad_coef) begin
              status_q <= status_q | StatusBadSize;
              state_q  <= StDone;
            end else begin
              state_q <= StPassStart;
            end
          end
        end
        StPassStart: begin
          x_q          <= '0;
          y_q          <= '0;
          in_pixels_q  <= 1'b1;
          flush_left_q <= 13'(3 * 32'(w_q) + 3 + Drain);
          state_q      <= StPass;
        end
        StPass: begin
          if (step) begin
            if (corner) begin
              count_q <= count_q + 32'd1;
              if (!corner_kept) status_q <= status_q | StatusOverflow;
            end
            if (x_q == wm1_q) begin
              x_q <= '0;
              y_q <= y_q + 13'd1;
              if (in_pixels_q && y_q == h_q - 13'd1) in_pixels_q <= 1'b0;
            end else begin
              x_q <= x_q + 12'd1;
            end
            if (!in_pixels_q) begin
              flush_left_q <= flush_left_q - 13'd1;
              if (flush_left_q == 13'd1) state_q <= StFlush;
            end
          end
        end
        // One cycle: the corner packer's partial word (if any) goes to its writer. The writer FIFO has room:
        // the step that would have overfilled it waited.
        StFlush: if (!wr_full[0]) state_q <= StDrain;
        StDrain: begin
          if (wr_empty == 3'b111 && wm_idle && !rd_busy) state_q <= StDone;
        end
        StDone: state_q <= StIdle;
        default: state_q <= StIdle;
      endcase
    end
  end

  logic unused;
  assign unused = ^{width_i[31:13], height_i[31:13], edge_i[31:13], next_width_i[31:12], next_height_i[31:12],
                    threshold_i[31:8], rd_data[63:32] & 32'h0};

endmodule
