// FAST-9/16 corner core: AXI4-Stream pixels in, corner records out, one raster step per clock.
//
// Linear-raster design (the same schedule as hls/fast/fast_accel.cc, so both are bit-exact by construction):
// every structure advances by one raster position per step with line wrap ignored, so "one line up" is always
// "width steps earlier" and one column counter addresses both line buffers. At step t (input position (x, y)):
//   - the 7x7 window's newest pixel is (x, y), its centre (x-3, y-3), scored when x >= 6, 6 <= y < height;
//   - the NMS centre is raster position t - 4w - 4, decided when 4w + 4 <= t <= (h + 1) w.
// The last centre, (w-4, h-4), is decided at t = (h + 1) w, so after the w*h pixel steps come w + 1 flush steps
// plus the pipeline depth (9): cycles per frame = w*h + w + 10 + a few control cycles, stalls excluded.
//
// Every pipeline register advances on the same `step` enable, so a TVALID gap or a full output FIFO freezes the
// whole pipeline: nothing is lost or duplicated. The only stall from the output side happens when a record is
// due and the FIFO is full.
//
// Bad arguments (width 0 or > MAX_WIDTH, height 0 or > 4095, threshold > 255) skip the frame: no pixel is
// read, the status bits are set and only the terminator is emitted. Misplaced TUSER/TLAST set the framing bit;
// exactly width*height pixels are read regardless.
`include "prim_axi_ports.svh"

module fast_core #(
  parameter int unsigned MAX_WIDTH  = fast_reg_pkg::MaxWidthDefault,
  parameter int unsigned FIFO_DEPTH = 16,
  localparam int unsigned AW = $clog2(MAX_WIDTH)
) (
  `PRIM_AP_CTRL_PORTS,  // clock, synchronous reset, ap_ctrl_hs handshake
  // arguments and results (results valid with done_o)
  input  logic [31:0] width_i,
  input  logic [31:0] height_i,
  input  logic [31:0] threshold_i,
  output logic [31:0] corner_count_o,
  output logic [31:0] status_o,
  // pixels
  input  logic [7:0]  src_tdata_i,
  input  logic        src_tvalid_i,
  output logic        src_tready_o,
  input  logic        src_tuser_i,
  input  logic        src_tlast_i,
  // corner records
  output logic [31:0] corners_tdata_o,
  output logic        corners_tvalid_o,
  input  logic        corners_tready_i,
  output logic        corners_tlast_o
);

  localparam int unsigned MaxHeight = fast_reg_pkg::MaxHeight;
  localparam logic [31:0] StatusBadWidth     = fast_reg_pkg::StatusBadWidth;
  localparam logic [31:0] StatusBadHeight    = fast_reg_pkg::StatusBadHeight;
  localparam logic [31:0] StatusBadThreshold = fast_reg_pkg::StatusBadThreshold;
  localparam logic [31:0] StatusFraming      = fast_reg_pkg::StatusFraming;
  localparam logic [31:0] TerminatorRecord   = fast_reg_pkg::TerminatorRecord;
  localparam int unsigned FlushExtra         = 9;  // pipeline depth from pixel to record

  typedef enum logic [1:0] {StIdle, StRun, StTerm, StDrain} state_e;
  state_e state_q;

  logic [11:0] w_q, h_q, wm1_q;
  logic [12:0] flush_last_q;     // w + FlushExtra: index of the last flush step
  logic [7:0]  t_q;
  logic [AW-1:0] x_q;            // raster position of the step (keeps counting through the flush)
  logic [12:0] y_q;
  logic        in_pixels_q;      // pixel steps (read the stream) vs flush steps
  logic [12:0] flush_cnt_q;
  logic [31:0] count_q, status_q;

  // ---------------------------------------------------------------- argument check
  logic [31:0] arg_err;
  always_comb begin
    arg_err = '0;
    if (width_i == 32'd0 || width_i > 32'(MAX_WIDTH)) arg_err |= StatusBadWidth;
    if (height_i == 32'd0 || height_i > 32'(MaxHeight)) arg_err |= StatusBadHeight;
    if (threshold_i > 32'(fast_reg_pkg::MaxThreshold)) arg_err |= StatusBadThreshold;
  end

  // ---------------------------------------------------------------- step control
  logic fifo_full, fifo_empty, fifo_push;
  logic [32:0] fifo_wdata;
  logic keep, push_due, step;
  logic [7:0] nms_centre;

  // nms tags at the decision stage (8 steps after their pixel)
  localparam int unsigned TagDepth = 9;
  logic [TagDepth-1:0] nms_ok_q;
  logic [TagDepth*12-1:0] cx_q, cy_q;

  assign push_due     = nms_ok_q[TagDepth-1] && keep;
  assign step         = state_q == StRun && (!in_pixels_q || src_tvalid_i) && !(fifo_full && push_due);
  assign src_tready_o = state_q == StRun && in_pixels_q && !(fifo_full && push_due);

  // ---------------------------------------------------------------- stage 0 tags
  logic [11:0] x12;
  logic        scored0, nms0;
  logic [11:0] cx0, cy0;
  assign x12 = 12'(x_q);
  assign scored0 = x12 >= 12'd6 && y_q >= 13'd6 && y_q < {1'b0, h_q};
  // 4w + 4 <= t <= (h + 1) w; the lower bound as written assumes w >= 4, and no corner exists below w = 7.
  assign nms0 = (y_q > 13'd4 || (y_q == 13'd4 && x12 >= 12'd4)) &&
                (y_q < {1'b0, h_q} + 13'd1 || (y_q == {1'b0, h_q} + 13'd1 && x12 == 12'd0));
  assign cx0 = x12 >= 12'd4 ? x12 - 12'd4 : x12 + w_q - 12'd4;
  assign cy0 = x12 >= 12'd4 ? y_q[11:0] - 12'd4 : y_q[11:0] - 12'd5;

  // ---------------------------------------------------------------- datapath
  logic [7:0] pixel;
  assign pixel = in_pixels_q ? src_tdata_i : 8'd0;

  logic [7*8-1:0] col;
  fast_line_buffer #(.DEPTH(MAX_WIDTH), .LINES(6), .DW(8)) u_pixel_lines (
    .clk_i,
    .en_i   (step),
    .addr_i (x_q),
    .data_i (pixel),
    .col_o  (col)
  );

  // Window element (c, r) at [(c*7 + r)*8 +: 8]: newest column c = 0.
  logic [7*7*8-1:0] win_q;
  logic [1:0]       scored_q;
  logic [7*AW-1:0]  xs_q;   // column of the step, delayed to the score stage
  always_ff @(posedge clk_i) begin
    if (step) begin
      win_q    <= {win_q[6*7*8-1:0], col};
      scored_q <= {scored_q[0], scored0};
      xs_q     <= {xs_q[6*AW-1:0], x_q};
      cx_q     <= {cx_q[(TagDepth-1)*12-1:0], cx0};
      cy_q     <= {cy_q[(TagDepth-1)*12-1:0], cy0};
    end
  end

  logic [7:0] score;
  fast_score u_score (
    .clk_i,
    .en_i        (step),
    .win_i       (win_q),
    .valid_i     (scored_q[1]),
    .threshold_i (t_q),
    .score_o     (score)
  );

  fast_nms #(.DEPTH(MAX_WIDTH)) u_nms (
    .clk_i,
    .en_i     (step),
    .addr_i   (xs_q[6*AW +: AW]),
    .score_i  (score),
    .keep_o   (keep),
    .centre_o (nms_centre)
  );

  // ---------------------------------------------------------------- output records
  logic [32:0] fifo_rdata;
  assign fifo_push  = (step && push_due) || (state_q == StTerm && !fifo_full);
  assign fifo_wdata = state_q == StTerm ? {1'b1, TerminatorRecord}
                                        : {1'b0, nms_centre, cy_q[(TagDepth-1)*12 +: 12], cx_q[(TagDepth-1)*12 +: 12]};

  logic [$clog2(FIFO_DEPTH):0] unused_fifo_count;
  prim_fifo_sync #(.DEPTH(FIFO_DEPTH), .DW(33), .SyncReset(1'b1)) u_fifo (
    .clk_i,
    .rst_ni  (!rst_i),
    .push_i  (fifo_push),
    .data_i  (fifo_wdata),
    .full_o  (fifo_full),
    .pop_i   (corners_tready_i),
    .data_o  (fifo_rdata),
    .empty_o (fifo_empty),
    .count_o (unused_fifo_count)
  );
  assign corners_tvalid_o = !fifo_empty;
  assign corners_tdata_o  = fifo_rdata[31:0];
  assign corners_tlast_o  = fifo_rdata[32];

  // ---------------------------------------------------------------- control
  assign done_o         = state_q == StDrain && fifo_empty;
  assign ready_o        = done_o;
  assign idle_o         = state_q == StIdle;
  assign corner_count_o = count_q;
  assign status_o       = status_q;

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      state_q      <= StIdle;
      nms_ok_q     <= '0;
      count_q      <= '0;
      status_q     <= '0;
      in_pixels_q  <= 1'b0;
      x_q          <= '0;
      y_q          <= '0;
      flush_cnt_q  <= '0;
      w_q          <= '0;
      h_q          <= '0;
      wm1_q        <= '0;
      t_q          <= '0;
      flush_last_q <= '0;
    end else begin
      unique case (state_q)
        StIdle: begin
          if (start_i) begin
            w_q          <= width_i[11:0];
            h_q          <= height_i[11:0];
            wm1_q        <= width_i[11:0] - 12'd1;
            t_q          <= threshold_i[7:0];
            flush_last_q <= 13'(width_i[11:0]) + 13'(FlushExtra);
            x_q          <= '0;
            y_q          <= '0;
            flush_cnt_q  <= '0;
            in_pixels_q  <= 1'b1;
            nms_ok_q     <= '0;  // records of an earlier frame still in the pipeline must not come out
            count_q      <= '0;
            status_q     <= arg_err;
            state_q      <= arg_err != '0 ? StTerm : StRun;
          end
        end
        StRun: begin
          if (step) begin
            nms_ok_q <= {nms_ok_q[TagDepth-2:0], nms0};
            if (push_due) count_q <= count_q + 32'd1;
            if (x12 == wm1_q) begin
              x_q <= '0;
              y_q <= y_q + 13'd1;
            end else begin
              x_q <= x_q + 1'b1;
            end
            if (in_pixels_q) begin
              if (src_tuser_i != (x12 == 12'd0 && y_q == 13'd0) || src_tlast_i != (x12 == wm1_q)) begin
                status_q <= status_q | StatusFraming;
              end
              if (x12 == wm1_q && y_q[11:0] == h_q - 12'd1) in_pixels_q <= 1'b0;
            end else begin
              flush_cnt_q <= flush_cnt_q + 13'd1;
              if (flush_cnt_q == flush_last_q) state_q <= StTerm;
            end
          end
        end
        StTerm: begin
          if (!fifo_full) state_q <= StDrain;
        end
        StDrain: begin
          if (fifo_empty) state_q <= StIdle;
        end
        default: state_q <= StIdle;
      endcase
    end
  end

endmodule
