// One output stream of orb_level: 64-bit words (with byte strobes) pushed one per pipeline step are buffered
// and offered to the shared write channel as bursts of at most 16 beats that never cross a 4 KiB boundary or a
// row end. Rows are `row_words` words long and `stride` bytes apart; row_words = 0 means one unbounded run (the
// corner list, whose length is only known at the end: final_i then releases a short last burst).
// A burst is offered only when all its beats are buffered, so W never waits on the pipeline.
module orb_row_writer #(
  parameter int unsigned FIFO_DEPTH = 32,
  localparam int unsigned CW = $clog2(FIFO_DEPTH) + 1
) (
  input  logic        clk_i,
  input  logic        rst_i,
  input  logic        start_i,
  input  logic [31:0] base_i,
  input  logic [31:0] stride_i,
  input  logic [12:0] row_words_i,
  // words in
  input  logic        push_i,
  input  logic [71:0] data_i,   // {strb[7:0], data[63:0]}
  output logic        full_o,
  input  logic        final_i,  // no further push will come
  // burst offer towards orb_axi_write_mux
  output logic        req_o,
  output logic [31:0] req_addr_o,
  output logic [3:0]  req_len_o,  // beats - 1
  input  logic        grant_i,
  // W beats
  input  logic        pop_i,
  output logic [71:0] head_o,
  output logic        empty_o
);

  logic [31:0] row_addr_q, addr_q, stride_q;
  logic [12:0] row_words_q, row_left_q;
  logic [CW-1:0] count;

  logic [9:0]  to_page;
  logic [12:0] len;
  assign to_page = 10'd512 - {1'b0, addr_q[11:3]};
  always_comb begin
    len = 13'(orb_level_reg_pkg::MaxBurstBeats);
    if (row_words_q != '0 && row_left_q < len) len = row_left_q;
    if ({3'b0, to_page} < len) len = {3'b0, to_page};
    if (final_i && 13'(count) < len) len = 13'(count);
  end

  assign req_o      = len != '0 && 13'(count) >= len;
  assign req_addr_o = addr_q;
  assign req_len_o  = 4'(len - 13'd1);

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      row_addr_q  <= '0;
      addr_q      <= '0;
      stride_q    <= '0;
      row_words_q <= '0;
      row_left_q  <= '0;
    end else if (start_i) begin
      row_addr_q  <= base_i;
      addr_q      <= base_i;
      stride_q    <= stride_i;
      row_words_q <= row_words_i;
      row_left_q  <= row_words_i;
    end else if (grant_i) begin
      if (row_words_q != '0 && len == row_left_q) begin
        row_addr_q <= row_addr_q + stride_q;
        addr_q     <= row_addr_q + stride_q;
        row_left_q <= row_words_q;
      end else begin
        addr_q     <= addr_q + {16'b0, len, 3'b0};
        row_left_q <= row_left_q - len;
      end
    end
  end

  prim_fifo_sync #(.DEPTH(FIFO_DEPTH), .DW(72), .SyncReset(1'b1)) u_fifo (
    .clk_i,
    .rst_ni  (!rst_i),
    .push_i,
    .data_i,
    .full_o,
    .pop_i,
    .data_o  (head_o),
    .empty_o,
    .count_o (count)
  );

endmodule
