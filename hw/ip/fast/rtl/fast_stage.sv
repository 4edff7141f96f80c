// FAST-9/16 with 3x3 non-maximum suppression on a linear raster, one raster step per enabled clock: the stage
// fast_core and orb_level_core (hw/ip/orb) both run, so their corners are the same by construction.
//
// The caller steps (x_i, y_i) over the frame in raster order and keeps stepping with pixel 0 through the flush;
// the line wrap is ignored, so "one line up" is always "w_i steps earlier" and x_i alone addresses both line
// buffers. At the step that takes pixel (x, y):
//   - col_o is the 7-pixel column at x, rows y-6 .. y, the one entering the 7x7 window (for callers that filter
//     the same window, e.g. a blur);
//   - the window centre (x-3, y-3) is scored when x >= 6 and 6 <= y < h: the scanned region [3, w-4] x [3, h-4],
//     which also zeroes the windows that straddle a line wrap or hold an earlier frame's lines;
//   - the NMS centre is raster position t - 4w - 4, decided when 4w + 4 <= t <= (h + 1) w.
// The decision reaches corner_o / cx_o / cy_o / score_o Latency steps after its pixel. Stale line-buffer contents
// never reach corner_o: a decided centre's neighbours were all scored in this frame.
//
// clear_i forgets the decisions still in the pipeline (a frame start), so none of an earlier frame comes out.
module fast_stage #(
  parameter int unsigned MAX_WIDTH = 2048,
  localparam int unsigned AW = $clog2(MAX_WIDTH),
  localparam int unsigned Latency = 9  // line buffer 1 + window 1 + score 5 + score lines 1 + NMS window 1
) (
  input  logic           clk_i,
  input  logic           rst_i,
  input  logic           clear_i,
  input  logic           en_i,
  // frame geometry and threshold, constant over a frame
  input  logic [11:0]    w_i,
  input  logic [12:0]    h_i,
  input  logic [7:0]     threshold_i,
  // the raster step
  input  logic [11:0]    x_i,
  input  logic [12:0]    y_i,
  input  logic [7:0]     pixel_i,
  output logic [7*8-1:0] col_o,     // element r = row y - r, element 0 = pixel_i
  // the NMS decision of this step
  output logic           corner_o,
  output logic [11:0]    cx_o,
  output logic [11:0]    cy_o,
  output logic [7:0]     score_o
);

  // ---------------------------------------------------------------- tags of the entering step
  logic        scored_d, nms_d;
  logic [11:0] cx_d, cy_d;
  assign scored_d = x_i >= 12'd6 && y_i >= 13'd6 && y_i < h_i;
  // 4w + 4 <= t <= (h + 1) w; the lower bound as written assumes w >= 4, and no corner exists below w = 7.
  assign nms_d = (y_i > 13'd4 || (y_i == 13'd4 && x_i >= 12'd4)) &&
                 (y_i < h_i + 13'd1 || (y_i == h_i + 13'd1 && x_i == 12'd0));
  assign cx_d = x_i >= 12'd4 ? x_i - 12'd4 : x_i + w_i - 12'd4;
  assign cy_d = x_i >= 12'd4 ? y_i[11:0] - 12'd4 : y_i[11:0] - 12'd5;

  // ---------------------------------------------------------------- pixel lines and 7x7 window
  logic [AW-1:0] addr;
  assign addr = AW'(x_i);

  fast_line_buffer #(.DEPTH(MAX_WIDTH), .LINES(6), .DW(8)) u_pixel_lines (
    .clk_i,
    .en_i,
    .addr_i (addr),
    .data_i (pixel_i),
    .col_o
  );

  // Window element (c, r) at [(c*7 + r)*8 +: 8]: newest column c = 0.
  logic [7*7*8-1:0]      win_q;
  logic [1:0]            scored_q;
  logic [7*AW-1:0]       xs_q;      // column of the step, delayed to the score stage
  logic [Latency*12-1:0] cx_q, cy_q;
  // Data registers without reset: only the nms_q tag decides whether they are looked at.
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      win_q    <= {win_q[6*7*8-1:0], col_o};
      scored_q <= {scored_q[0], scored_d};
      xs_q     <= {xs_q[6*AW-1:0], addr};
      cx_q     <= {cx_q[(Latency-1)*12-1:0], cx_d};
      cy_q     <= {cy_q[(Latency-1)*12-1:0], cy_d};
    end
  end

  logic [Latency-1:0] nms_q;
  always_ff @(posedge clk_i) begin
    if (rst_i || clear_i) nms_q <= '0;
    else if (en_i) nms_q <= {nms_q[Latency-2:0], nms_d};
  end

  // ---------------------------------------------------------------- score and NMS
  logic [7:0] score;
  fast_score u_score (
    .clk_i,
    .en_i,
    .win_i       (win_q),
    .valid_i     (scored_q[1]),
    .threshold_i,
    .score_o     (score)
  );

  logic keep;
  fast_nms #(.DEPTH(MAX_WIDTH)) u_nms (
    .clk_i,
    .en_i,
    .addr_i   (xs_q[6*AW +: AW]),
    .score_i  (score),
    .keep_o   (keep),
    .centre_o (score_o)
  );

  assign corner_o = nms_q[Latency-1] && keep;
  assign cx_o     = cx_q[(Latency-1)*12 +: 12];
  assign cy_o     = cy_q[(Latency-1)*12 +: 12];

endmodule
