// AXI4 read engine: `rows` rows of `row_words` 64-bit words, row r at base + r * stride, as INCR bursts of at
// most 16 beats that never cross a 4 KiB boundary, into a show-ahead FIFO. A burst is requested only when the
// FIFO has room for it and for everything still in flight (credits), so RREADY stays high and the memory never
// waits on the pipeline. An error response is remembered (err_o) and its data still delivered, so the consumer
// sees exactly the words it expects and the run ends normally.
module orb_axi_reader #(
  parameter int unsigned FIFO_DEPTH = 64,
  localparam int unsigned CW = $clog2(FIFO_DEPTH) + 1
) (
  input  logic        clk_i,
  input  logic        rst_i,
  // configuration, taken on start_i
  input  logic        start_i,
  input  logic [31:0] base_i,
  input  logic [31:0] stride_i,
  input  logic [12:0] row_words_i,  // >= 1
  input  logic [12:0] rows_i,       // >= 1
  output logic        busy_o,       // requests to issue or beats in flight
  output logic        err_o,
  // AXI4 read address / data
  output logic [31:0] araddr_o,
  output logic [7:0]  arlen_o,
  output logic        arvalid_o,
  input  logic        arready_i,
  input  logic [63:0] rdata_i,
  input  logic [1:0]  rresp_i,
  input  logic        rvalid_i,
  output logic        rready_o,
  // words out
  output logic [63:0] data_o,
  output logic        valid_o,
  input  logic        pop_i
);

  logic        issuing_q, arvalid_q, err_q;
  logic [31:0] row_addr_q, addr_q, stride_q;
  logic [12:0] row_words_q, row_left_q, rows_left_q;
  logic [7:0]  arlen_q;
  logic [CW-1:0] inflight_q;
  logic [CW-1:0] fifo_count;
  logic        fifo_empty, fifo_full;

  // Burst length: up to 16, the rest of the row, the rest of the 4 KiB page.
  logic [9:0]  to_page;
  logic [12:0] len;
  assign to_page = 10'd512 - {1'b0, addr_q[11:3]};
  always_comb begin
    len = 13'(orb_level_reg_pkg::MaxBurstBeats);
    if (row_left_q < len) len = row_left_q;
    if ({3'b0, to_page} < len) len = {3'b0, to_page};
  end

  logic credit_ok, issue;
  assign credit_ok = 32'(fifo_count) + 32'(inflight_q) + 32'(len) <= 32'(FIFO_DEPTH);
  assign issue     = issuing_q && !arvalid_q && credit_ok;

  logic beat;
  assign beat = rvalid_i && rready_o;

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      issuing_q   <= 1'b0;
      arvalid_q   <= 1'b0;
      err_q       <= 1'b0;
      row_addr_q  <= '0;
      addr_q      <= '0;
      stride_q    <= '0;
      row_words_q <= '0;
      row_left_q  <= '0;
      rows_left_q <= '0;
      arlen_q     <= '0;
      inflight_q  <= '0;
    end else begin
      if (start_i) begin
        issuing_q   <= 1'b1;
        err_q       <= 1'b0;
        row_addr_q  <= base_i;
        addr_q      <= base_i;
        stride_q    <= stride_i;
        row_words_q <= row_words_i;
        row_left_q  <= row_words_i;
        rows_left_q <= rows_i;
      end else if (issue) begin
        arvalid_q <= 1'b1;
        arlen_q   <= 8'(len - 13'd1);
        if (len == row_left_q) begin
          row_addr_q  <= row_addr_q + stride_q;
          addr_q      <= row_addr_q + stride_q;
          row_left_q  <= row_words_q;
          rows_left_q <= rows_left_q - 13'd1;
          if (rows_left_q == 13'd1) issuing_q <= 1'b0;
        end else begin
          addr_q     <= addr_q + {16'b0, len, 3'b0};
          row_left_q <= row_left_q - len;
        end
      end else if (arvalid_q && arready_i) begin
        arvalid_q <= 1'b0;
      end
      // Credits are taken when the request is formed and returned beat by beat.
      inflight_q <= inflight_q + (issue ? CW'(len) : '0) - (beat ? CW'(1) : '0);
      if (beat && rresp_i != 2'b00) err_q <= 1'b1;
    end
  end

  // The address of the burst being offered is the one before the update above.
  logic [31:0] araddr_q;
  always_ff @(posedge clk_i) begin
    if (rst_i) araddr_q <= '0;
    else if (issue) araddr_q <= addr_q;
  end

  assign araddr_o  = araddr_q;
  assign arlen_o   = arlen_q;
  assign arvalid_o = arvalid_q;
  assign rready_o  = 1'b1;
  assign busy_o    = issuing_q || arvalid_q || inflight_q != '0;
  assign err_o     = err_q;

  prim_fifo_sync #(.DEPTH(FIFO_DEPTH), .DW(64), .SyncReset(1'b1)) u_fifo (
    .clk_i,
    .rst_ni  (!rst_i),
    .push_i  (beat),
    .data_i  (rdata_i),
    .full_o  (fifo_full),
    .pop_i   (pop_i),
    .data_o  (data_o),
    .empty_o (fifo_empty),
    .count_o (fifo_count)
  );
  assign valid_o = !fifo_empty;

  // Credits keep the FIFO from filling past its depth; full is only observable in a broken harness.
  logic unused_full;
  assign unused_full = fifo_full;

endmodule
