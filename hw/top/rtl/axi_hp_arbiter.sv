// N AXI4 masters (single ID, in-order, INCR bursts) onto one HP port. Reads and writes are arbitrated
// independently, round-robin among the masters with a request (reads optionally with master 0 first and a cap on
// the others' bursts in flight, ReadPriority0 / ReadCapOthers), and a choice is held until the port accepts it
// (AXI forbids changing a shown request). Because the port answers in order, a small FIFO of master numbers per
// direction routes the responses: R beats to the master at the head of the read FIFO (popped on RLAST), W beats
// from the master at the head of the W FIFO (popped on WLAST), B responses to the head of the B FIFO. A master's W
// beats wait until all earlier-granted bursts' beats have gone; a master may not present W before its AW is
// granted and then block others, since W is taken only from the head. Requests stop while a FIFO is full
// (Outstanding bursts per direction).
`include "prim_axi_ports.svh"

module axi_hp_arbiter #(
  parameter int unsigned N = 2,
  parameter int unsigned Outstanding = 16,  // power of two
  // Reads: master 0 wins whenever it asks (a streaming master that must keep its pace), the others round-robin
  // behind it. Writes stay round-robin.
  parameter bit          ReadPriority0 = 1'b0,
  // Read bursts the other masters may have in flight together (0 = only the FIFO bounds them). The port answers
  // in order, so every burst queued ahead of master 0's adds its beats to master 0's latency.
  parameter int unsigned ReadCapOthers = 0,
  localparam int unsigned SW = N > 1 ? $clog2(N) : 1
) (
  input  logic clk_i,
  input  logic rst_ni,
  // masters (index i at [i])
  input  logic [N-1:0][31:0] s_araddr_i,
  input  logic [N-1:0][7:0]  s_arlen_i,
  input  logic [N-1:0]       s_arvalid_i,
  output logic [N-1:0]       s_arready_o,
  output logic [63:0]        s_rdata_o,
  output logic [1:0]         s_rresp_o,
  output logic               s_rlast_o,
  output logic [N-1:0]       s_rvalid_o,
  input  logic [N-1:0]       s_rready_i,
  input  logic [N-1:0][31:0] s_awaddr_i,
  input  logic [N-1:0][7:0]  s_awlen_i,
  input  logic [N-1:0]       s_awvalid_i,
  output logic [N-1:0]       s_awready_o,
  input  logic [N-1:0][63:0] s_wdata_i,
  input  logic [N-1:0][7:0]  s_wstrb_i,
  input  logic [N-1:0]       s_wlast_i,
  input  logic [N-1:0]       s_wvalid_i,
  output logic [N-1:0]       s_wready_o,
  output logic [1:0]         s_bresp_o,
  output logic [N-1:0]       s_bvalid_o,
  input  logic [N-1:0]       s_bready_i,
  // the port
  `PRIM_AXI_M_PORTS
);

  // ---------------------------------------------------------------- request arbitration (one per direction)
  logic [SW-1:0] ar_sel, aw_sel;
  logic          ar_any, aw_any;
  logic          r_fifo_full, w_fifo_full, b_fifo_full;

  localparam int unsigned CW = $clog2(Outstanding + 1);
  logic [CW-1:0] others_rd_q;
  logic [N-1:0]  ar_allowed;
  always_comb begin
    ar_allowed = {N{!r_fifo_full}};
    if (ReadCapOthers != 0 && others_rd_q >= CW'(ReadCapOthers)) ar_allowed[N-1:1] = '0;
  end

  axi_hp_pick #(.N(N), .FixedPriority(ReadPriority0)) u_pick_ar (
    .clk_i, .rst_ni,
    .req_i     (s_arvalid_i & ar_allowed),
    .accept_i  (m_arvalid_o && m_arready_i),
    .sel_o     (ar_sel),
    .valid_o   (ar_any)
  );
  axi_hp_pick #(.N(N)) u_pick_aw (
    .clk_i, .rst_ni,
    .req_i     (s_awvalid_i & {N{!w_fifo_full && !b_fifo_full}}),
    .accept_i  (m_awvalid_o && m_awready_i),
    .sel_o     (aw_sel),
    .valid_o   (aw_any)
  );

  assign m_araddr_o  = s_araddr_i[ar_sel];
  assign m_arlen_o   = s_arlen_i[ar_sel];
  assign m_arvalid_o = ar_any;
  assign m_awaddr_o  = s_awaddr_i[aw_sel];
  assign m_awlen_o   = s_awlen_i[aw_sel];
  assign m_awvalid_o = aw_any;
  always_comb begin
    s_arready_o = '0;
    s_awready_o = '0;
    if (ar_any) s_arready_o[ar_sel] = m_arready_i;
    if (aw_any) s_awready_o[aw_sel] = m_awready_i;
  end

  // ---------------------------------------------------------------- routing FIFOs
  logic [SW-1:0] r_head, w_head, b_head;
  logic          r_empty, w_empty, b_empty;
  logic          r_done, w_done, b_done;

  assign r_done = m_rvalid_i && m_rready_o && m_rlast_i;
  assign w_done = m_wvalid_o && m_wready_i && m_wlast_o;
  assign b_done = m_bvalid_i && m_bready_o;

  logic [$clog2(Outstanding):0] unused_r_count, unused_w_count, unused_b_count;
  prim_fifo_sync #(.DEPTH(Outstanding), .DW(SW)) u_r_fifo (
    .clk_i, .rst_ni,
    .push_i (m_arvalid_o && m_arready_i), .data_i (ar_sel), .full_o (r_fifo_full),
    .pop_i  (r_done), .data_o (r_head), .empty_o (r_empty),
    .count_o (unused_r_count)
  );
  prim_fifo_sync #(.DEPTH(Outstanding), .DW(SW)) u_w_fifo (
    .clk_i, .rst_ni,
    .push_i (m_awvalid_o && m_awready_i), .data_i (aw_sel), .full_o (w_fifo_full),
    .pop_i  (w_done), .data_o (w_head), .empty_o (w_empty),
    .count_o (unused_w_count)
  );
  prim_fifo_sync #(.DEPTH(Outstanding), .DW(SW)) u_b_fifo (
    .clk_i, .rst_ni,
    .push_i (m_awvalid_o && m_awready_i), .data_i (aw_sel), .full_o (b_fifo_full),
    .pop_i  (b_done), .data_o (b_head), .empty_o (b_empty),
    .count_o (unused_b_count)
  );

  logic others_ar, others_r_done;
  assign others_ar     = m_arvalid_o && m_arready_i && ar_sel != '0;
  assign others_r_done = r_done && r_head != '0;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      others_rd_q <= '0;
    end else if (others_ar && !others_r_done) begin
      others_rd_q <= others_rd_q + CW'(1);
    end else if (others_r_done && !others_ar) begin
      others_rd_q <= others_rd_q - CW'(1);
    end
  end

  // R: to the master whose burst is oldest.
  assign s_rdata_o  = m_rdata_i;
  assign s_rresp_o  = m_rresp_i;
  assign s_rlast_o  = m_rlast_i;
  assign m_rready_o = !r_empty && s_rready_i[r_head];
  always_comb begin
    s_rvalid_o = '0;
    if (!r_empty) s_rvalid_o[r_head] = m_rvalid_i;
  end

  // W: from the master whose AW is oldest among those with beats still to send.
  assign m_wdata_o  = s_wdata_i[w_head];
  assign m_wstrb_o  = s_wstrb_i[w_head];
  assign m_wlast_o  = s_wlast_i[w_head];
  assign m_wvalid_o = !w_empty && s_wvalid_i[w_head];
  always_comb begin
    s_wready_o = '0;
    if (!w_empty) s_wready_o[w_head] = m_wready_i;
  end

  // B: in AW order.
  assign s_bresp_o  = m_bresp_i;
  assign m_bready_o = !b_empty && s_bready_i[b_head];
  always_comb begin
    s_bvalid_o = '0;
    if (!b_empty) s_bvalid_o[b_head] = m_bvalid_i;
  end

endmodule
