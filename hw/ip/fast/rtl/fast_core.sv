// FAST-9/16 corner core: AXI4-Stream pixels in, corner records out, one raster step per clock.
//
// Linear-raster design (the same schedule as hls/fast/fast_accel.cc, so both are bit-exact by construction): the
// core steps the raster position (x, y) and fast_stage (the FAST + NMS stage orb_level_core runs too) scores the
// centre (x-3, y-3) and decides the NMS centre at raster position t - 4w - 4, for 4w + 4 <= t <= (h + 1) w.
// The last centre, (w-4, h-4), is decided at t = (h + 1) w, so after the w*h pixel steps come w + 1 flush steps
// plus the stage's latency (9): cycles per frame = w*h + w + 10 + a few control cycles, stalls excluded.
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
  localparam int unsigned FlushExtra         = 9;  // fast_stage's latency from pixel to decision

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
  logic corner, step;
  logic [11:0] x12, cx, cy;
  logic [7:0] score;
  assign x12          = 12'(x_q);
  assign step         = state_q == StRun && (!in_pixels_q || src_tvalid_i) && !(fifo_full && corner);
  assign src_tready_o = state_q == StRun && in_pixels_q && !(fifo_full && corner);

  // ---------------------------------------------------------------- FAST + NMS
  logic [7:0] pixel;
  assign pixel = in_pixels_q ? src_tdata_i : 8'd0;

  logic [7*8-1:0] unused_col;
  fast_stage #(.MAX_WIDTH(MAX_WIDTH)) u_stage (
    .clk_i,
    .rst_i,
    .clear_i     (state_q == StIdle && start_i),  // decisions of an earlier frame must not come out
    .en_i        (step),
    .w_i         (w_q),
    .h_i         ({1'b0, h_q}),
    .threshold_i (t_q),
    .x_i         (x12),
    .y_i         (y_q),
    .pixel_i     (pixel),
    .col_o       (unused_col),
    .corner_o    (corner),
    .cx_o        (cx),
    .cy_o        (cy),
    .score_o     (score)
  );

  // ---------------------------------------------------------------- output records
  logic [32:0] fifo_rdata;
  assign fifo_push  = (step && corner) || (state_q == StTerm && !fifo_full);
  assign fifo_wdata = state_q == StTerm ? {1'b1, TerminatorRecord}
                                        : {1'b0, score, cy, cx};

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
            count_q      <= '0;
            status_q     <= arg_err;
            state_q      <= arg_err != '0 ? StTerm : StRun;
          end
        end
        StRun: begin
          if (step) begin
            if (corner) count_q <= count_q + 32'd1;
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
