// Packs the elements of one output stream (8-bit pixels or 32-bit corner records) into little-endian 64-bit
// words with byte strobes. A word is due when it is full or the element ends its row (eol_i), so each row starts
// a new word (rows are 8-byte aligned). push_o is combinational from the caller's stage registers and the count:
// the pipeline step waits while a word is due and the writer is full. flush_i emits a partly filled word
// (the corner list's last record).
module orb_packer #(
  parameter int unsigned EW = 8,  // element bits: 8 or 32
  localparam int unsigned N  = 64 / EW,
  localparam int unsigned NW = $clog2(N) > 0 ? $clog2(N) : 1
) (
  input  logic          clk_i,
  input  logic          rst_i,
  input  logic          clear_i,   // start of a run
  input  logic          en_i,      // pipeline step
  input  logic          valid_i,
  input  logic [EW-1:0] elem_i,
  input  logic          eol_i,
  input  logic          flush_i,   // outside steps: emit the partial word if any
  output logic          due_o,     // a word leaves on this step (or flush)
  output logic [71:0]   word_o     // {strb, data}
);

  logic [63:0]   acc_q;
  logic [NW-1:0] cnt_q;
  logic          partial;
  assign partial = cnt_q != '0;

  logic [63:0] merged;
  logic [7:0]  strb;
  always_comb begin
    merged = acc_q;
    if (!flush_i) merged[EW*cnt_q +: EW] = elem_i;
    strb = '0;
    for (int k = 0; k < 8; k++) begin
      if (flush_i) begin
        if (32'(k) < 32'(cnt_q) * (EW / 8)) strb[k] = 1'b1;
      end else begin
        if (32'(k) < (32'(cnt_q) + 1) * (EW / 8)) strb[k] = 1'b1;
      end
    end
  end

  assign due_o  = flush_i ? partial : (valid_i && (cnt_q == NW'(N - 1) || eol_i));
  assign word_o = {strb, merged};

  always_ff @(posedge clk_i) begin
    if (rst_i || clear_i) begin
      acc_q <= '0;
      cnt_q <= '0;
    end else if (flush_i) begin
      acc_q <= '0;
      cnt_q <= '0;
    end else if (en_i && valid_i) begin
      if (due_o) begin
        acc_q <= '0;
        cnt_q <= '0;
      end else begin
        acc_q <= merged;
        cnt_q <= cnt_q + 1'b1;
      end
    end
  end

endmodule
