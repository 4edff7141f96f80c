// Simple-mode stream DMA with the register map of the Xilinx AXI DMA (PG021, no scatter-gather, no data
// realignment engine): MM2S reads a buffer from memory into an AXI4-Stream, S2MM writes a stream into memory
// until TLAST. This is what the board design uses in front of each streaming accelerator, so one driver
// programs both. Behaviour kept from PG021 that drivers trip over on the board:
//  * the length registers hold only `cfg_len_width_i` bits (8..26, a build option of the vendor IP; a runtime
//    input here so the tests can model a 14-bit build): longer lengths are silently truncated;
//  * addresses must be aligned to the 64-bit memory word (no DRE): otherwise DMAIntErr;
//  * S2MM completes only on TLAST; a packet longer than the programmed length is DMAIntErr;
//  * SLVERR / DECERR responses set DMASlvErr / DMADecErr; any error halts the channel (RS cleared) until a
//    soft reset (DMACR bit 2, on either channel, resets both).
// The stream widths are parameters (8..64 bits); memory side is one 64-bit AXI master (HP port width) with
// bursts of up to 16 beats that never cross a 4 KiB boundary. Responses are always accepted so that a soft reset
// with transactions in flight cannot wedge the port.
`include "prim_axi_ports.svh"

module axis_dma #(
  parameter int unsigned Mm2sWidth = 8,
  parameter int unsigned S2mmWidth = 64,
  parameter int unsigned FifoDepth = 32
) (
  input  logic clk_i,
  input  logic rst_ni,
  input  logic [4:0] cfg_len_width_i,

  // AXI4-Lite register port (byte offsets 0x00..0x5C used)
  `PRIM_AXIL_S_PORTS,

  // AXI master into memory (AXI3-compatible subset: INCR bursts of 1..16 beats, 64-bit)
  `PRIM_AXI_M_PORTS,

  // MM2S stream out
  output logic [Mm2sWidth-1:0] mm2s_tdata_o,
  output logic                 mm2s_tvalid_o,
  input  logic                 mm2s_tready_i,
  output logic                 mm2s_tlast_o,
  // S2MM stream in
  input  logic [S2mmWidth-1:0] s2mm_tdata_i,
  input  logic                 s2mm_tvalid_i,
  output logic                 s2mm_tready_o,
  input  logic                 s2mm_tlast_i,

  output logic mm2s_introut_o,
  output logic s2mm_introut_o
);
  localparam int unsigned Mm2sBytes = Mm2sWidth / 8;
  localparam int unsigned S2mmBytes = S2mmWidth / 8;
  localparam int unsigned Mm2sSub = 64 / Mm2sWidth;
  localparam int unsigned S2mmSub = 64 / S2mmWidth;
  localparam int unsigned SubW = 4;
  localparam int unsigned PtrW = $clog2(FifoDepth);
  localparam int unsigned CntW = PtrW + 1;

  // DMASR bits
  localparam int unsigned SrHalted = 0;
  localparam int unsigned SrIdle = 1;
  localparam int unsigned SrIntErr = 4;
  localparam int unsigned SrDecErr = 6;
  localparam int unsigned SrIocIrq = 12;
  localparam int unsigned SrErrIrq = 14;

  logic [25:0] len_mask;
  always_comb begin
    logic [4:0] w;
    w = cfg_len_width_i < 5'd8 ? 5'd8 : (cfg_len_width_i > 5'd26 ? 5'd26 : cfg_len_width_i);
    len_mask = 26'((32'h1 << w) - 32'h1);
  end

  // ---------------- registers ----------------
  logic [31:0] mm_cr_q, s_cr_q;
  logic [31:0] mm_sa_q, s_da_q;
  logic [25:0] mm_len_q, s_len_q;
  logic        mm_busy_q, s_busy_q;
  logic [2:0]  mm_err_q, s_err_q;   // {dec, slv, int}
  logic        mm_ioc_q, s_ioc_q, mm_erri_q, s_erri_q;

  // register port handshakes (one write / one read at a time)
  logic        wr_en, rd_pending_q;
  logic [31:0] rd_data_q;
  logic        b_pending_q;
  logic [6:0]  wr_addr, rd_addr;
  assign wr_addr = s_awaddr_i[6:0];
  assign rd_addr = s_araddr_i[6:0];
  assign wr_en = s_awvalid_i && s_wvalid_i && !b_pending_q;
  assign s_awready_o = wr_en;
  assign s_wready_o = wr_en;
  assign s_bvalid_o = b_pending_q;
  assign s_bresp_o = 2'b00;
  assign s_arready_o = s_arvalid_i && !rd_pending_q;
  assign s_rvalid_o = rd_pending_q;
  assign s_rdata_o = rd_data_q;
  assign s_rresp_o = 2'b00;

  logic [31:0] mm_sr, s_sr;
  always_comb begin
    mm_sr = '0;
    mm_sr[SrHalted] = !mm_cr_q[0];
    mm_sr[SrIdle] = mm_cr_q[0] && !mm_busy_q;
    mm_sr[SrDecErr:SrIntErr] = mm_err_q;
    mm_sr[SrIocIrq] = mm_ioc_q;
    mm_sr[SrErrIrq] = mm_erri_q;
    s_sr = '0;
    s_sr[SrHalted] = !s_cr_q[0];
    s_sr[SrIdle] = s_cr_q[0] && !s_busy_q;
    s_sr[SrDecErr:SrIntErr] = s_err_q;
    s_sr[SrIocIrq] = s_ioc_q;
    s_sr[SrErrIrq] = s_erri_q;
  end

  logic [31:0] rd_mux;
  always_comb begin
    unique case (rd_addr)
      7'h00: rd_mux = mm_cr_q;
      7'h04: rd_mux = mm_sr;
      7'h18: rd_mux = mm_sa_q;
      7'h28: rd_mux = {6'd0, mm_len_q};
      7'h30: rd_mux = s_cr_q;
      7'h34: rd_mux = s_sr;
      7'h48: rd_mux = s_da_q;
      7'h58: rd_mux = {6'd0, s_len_q};
      default: rd_mux = '0;
    endcase
  end

  logic soft_reset;
  assign soft_reset = wr_en && ((wr_addr == 7'h00) || (wr_addr == 7'h30)) && s_wdata_i[2];
  logic mm_start, s_start;
  assign mm_start = wr_en && wr_addr == 7'h28 && !mm_busy_q && mm_cr_q[0] && (s_wdata_i[25:0] & len_mask) != '0;
  assign s_start = wr_en && wr_addr == 7'h58 && !s_busy_q && s_cr_q[0] && (s_wdata_i[25:0] & len_mask) != '0;

  // ---------------- MM2S ----------------
  logic [63:0]      mm_fifo_q [FifoDepth];
  logic [PtrW-1:0]  mm_wr_ptr_q, mm_rd_ptr_q;
  logic [CntW-1:0]  mm_count_q;
  logic [31:0]      mm_araddr_q;
  logic [23:0]      mm_words_left_q;   // words still to request
  logic [25:0]      mm_beats_left_q;   // stream beats still to emit
  logic [CntW:0]    mm_outstanding_q;  // words requested, not yet returned
  logic             mm_ar_pending_q;
  logic [7:0]       mm_arlen_q;
  logic [SubW-1:0]  mm_sub_q;

  // burst length: up to 16 words, never across a 4 KiB boundary
  logic [9:0] mm_room_4k;
  logic [4:0] mm_blen;
  always_comb begin
    mm_room_4k = 10'd512 - {1'b0, mm_araddr_q[11:3]};
    mm_blen = 5'd16;
    if (mm_words_left_q < 24'd16) mm_blen = mm_words_left_q[4:0];
    if (mm_room_4k < 10'(mm_blen)) mm_blen = mm_room_4k[4:0];
  end
  logic mm_can_issue;
  assign mm_can_issue = mm_busy_q && mm_err_q == '0 && !mm_ar_pending_q && mm_words_left_q != '0 &&
                        (CntW + 2)'(mm_outstanding_q) + (CntW + 2)'(mm_count_q) + (CntW + 2)'(mm_blen) <=
                        (CntW + 2)'(FifoDepth);

  assign m_araddr_o = mm_araddr_q;
  assign m_arlen_o = mm_arlen_q;
  assign m_arvalid_o = mm_ar_pending_q;
  assign m_rready_o = 1'b1;
  logic mm_r_take;
  assign mm_r_take = m_rvalid_i && mm_outstanding_q != '0;
  logic mm_r_bad;
  assign mm_r_bad = mm_r_take && m_rresp_i != 2'b00;

  logic [63:0] mm_head;
  assign mm_head = mm_fifo_q[mm_rd_ptr_q];
  assign mm2s_tdata_o = mm_head[mm_sub_q * Mm2sWidth +: Mm2sWidth];
  assign mm2s_tvalid_o = mm_busy_q && mm_err_q == '0 && mm_count_q != '0 && mm_beats_left_q != '0;
  assign mm2s_tlast_o = mm_beats_left_q == 26'd1;
  logic mm_beat, mm_pop, mm_push;
  assign mm_beat = mm2s_tvalid_o && mm2s_tready_i;
  assign mm_pop = mm_beat && (mm_sub_q == SubW'(Mm2sSub - 1) || mm_beats_left_q == 26'd1);
  assign mm_push = mm_r_take && !mm_r_bad && mm_err_q == '0 && mm_busy_q;

  // bad programming caught at start: misaligned address or a length that is not whole stream beats
  logic [25:0] mm_len_new, s_len_new;
  assign mm_len_new = s_wdata_i[25:0] & len_mask;
  assign s_len_new = s_wdata_i[25:0] & len_mask;
  logic mm_start_bad, s_start_bad;
  assign mm_start_bad = mm_sa_q[2:0] != '0 || (mm_len_new % 26'(Mm2sBytes)) != '0;
  assign s_start_bad = s_da_q[2:0] != '0 || (s_len_new % 26'(S2mmBytes)) != '0;

  // ---------------- S2MM ----------------
  logic [63:0]      s_fifo_data_q [FifoDepth];
  logic [7:0]       s_fifo_strb_q [FifoDepth];
  logic             s_fifo_last_q [FifoDepth];
  logic [PtrW-1:0]  s_wr_ptr_q, s_rd_ptr_q;
  logic [CntW-1:0]  s_count_q;
  logic             s_last_in_fifo_q;
  logic [63:0]      s_pack_q;
  logic [7:0]       s_pack_strb_q;
  logic [SubW-1:0]  s_sub_q;
  logic [25:0]      s_received_q;
  logic             s_tlast_seen_q;
  logic [31:0]      s_awaddr_q;
  logic             s_aw_pending_q;
  logic [7:0]       s_awlen_q;
  logic             s_w_active_q;
  logic [4:0]       s_w_left_q;
  logic [4:0]       s_b_outstanding_q;

  assign s2mm_tready_o = s_busy_q && s_err_q == '0 && !s_tlast_seen_q && s_count_q < CntW'(FifoDepth);
  logic s_beat;
  assign s_beat = s2mm_tvalid_i && s2mm_tready_o;
  logic s_beat_fills;   // this beat reaches the programmed length
  assign s_beat_fills = s_received_q + 26'(S2mmBytes) >= s_len_q;
  logic s_word_done;
  assign s_word_done = s_beat && (s_sub_q == SubW'(S2mmSub - 1) || s2mm_tlast_i || s_beat_fills);
  logic [63:0] s_word_data;
  logic [7:0]  s_word_strb;
  always_comb begin
    s_word_data = s_pack_q;
    s_word_strb = s_pack_strb_q;
    s_word_data[s_sub_q * S2mmWidth +: S2mmWidth] = s2mm_tdata_i;
    s_word_strb[s_sub_q * S2mmBytes +: S2mmBytes] = '1;
  end

  logic [9:0] s_room_4k;
  logic [4:0] s_blen;
  always_comb begin
    s_room_4k = 10'd512 - {1'b0, s_awaddr_q[11:3]};
    s_blen = 5'd16;
    if (s_count_q < CntW'(16)) s_blen = 5'(s_count_q);
    if (s_room_4k < 10'(s_blen)) s_blen = s_room_4k[4:0];
  end
  // a burst goes out when it is full (16 words or up to the 4 KiB boundary), or the packet (or an error) ends
  logic s_can_issue;
  assign s_can_issue = s_busy_q && !s_aw_pending_q && !s_w_active_q && s_count_q != '0 &&
                       (s_count_q >= CntW'(16) || s_last_in_fifo_q || s_err_q != '0 ||
                        s_room_4k <= 10'(s_count_q)) && s_b_outstanding_q < 5'd15;

  assign m_awaddr_o = s_awaddr_q;
  assign m_awlen_o = s_awlen_q;
  assign m_awvalid_o = s_aw_pending_q;
  assign m_wdata_o = s_fifo_data_q[s_rd_ptr_q];
  assign m_wstrb_o = s_fifo_strb_q[s_rd_ptr_q];
  assign m_wlast_o = s_w_left_q == 5'd1;
  assign m_wvalid_o = s_w_active_q && !s_aw_pending_q;
  assign m_bready_o = 1'b1;
  logic s_w_beat, s_b_take, s_b_bad;
  assign s_w_beat = m_wvalid_o && m_wready_i;
  assign s_b_take = m_bvalid_i && s_b_outstanding_q != '0;
  assign s_b_bad = s_b_take && m_bresp_i != 2'b00;
  logic s_push, s_pop;
  assign s_push = s_word_done;
  assign s_pop = s_w_beat;

  assign mm2s_introut_o = (mm_ioc_q && mm_cr_q[12]) || (mm_erri_q && mm_cr_q[14]);
  assign s2mm_introut_o = (s_ioc_q && s_cr_q[12]) || (s_erri_q && s_cr_q[14]);

  // rlast is implied by the beat count; the burst bookkeeping needs only the outstanding word count.
  logic unused_rlast;
  assign unused_rlast = m_rlast_i;
  // registers are whole words at 7-bit offsets; upper address bits were decoded by the crossbar
  logic [2:0] unused_reg_port;
  assign unused_reg_port = {^s_wstrb_i, ^s_awaddr_i[31:7], ^s_araddr_i[31:7]};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      b_pending_q <= 1'b0;
      rd_pending_q <= 1'b0;
      rd_data_q <= '0;
      mm_cr_q <= 32'h0001_0000;
      s_cr_q <= 32'h0001_0000;
      mm_sa_q <= '0;
      s_da_q <= '0;
      mm_len_q <= '0;
      s_len_q <= '0;
      mm_busy_q <= 1'b0;
      s_busy_q <= 1'b0;
      mm_err_q <= '0;
      s_err_q <= '0;
      mm_ioc_q <= 1'b0;
      s_ioc_q <= 1'b0;
      mm_erri_q <= 1'b0;
      s_erri_q <= 1'b0;
      mm_wr_ptr_q <= '0;
      mm_rd_ptr_q <= '0;
      mm_count_q <= '0;
      mm_araddr_q <= '0;
      mm_words_left_q <= '0;
      mm_beats_left_q <= '0;
      mm_outstanding_q <= '0;
      mm_ar_pending_q <= 1'b0;
      mm_arlen_q <= '0;
      mm_sub_q <= '0;
      s_wr_ptr_q <= '0;
      s_rd_ptr_q <= '0;
      s_count_q <= '0;
      s_last_in_fifo_q <= 1'b0;
      s_pack_q <= '0;
      s_pack_strb_q <= '0;
      s_sub_q <= '0;
      s_received_q <= '0;
      s_tlast_seen_q <= 1'b0;
      s_awaddr_q <= '0;
      s_aw_pending_q <= 1'b0;
      s_awlen_q <= '0;
      s_w_active_q <= 1'b0;
      s_w_left_q <= '0;
      s_b_outstanding_q <= '0;
    end else begin
      // register port
      if (wr_en) b_pending_q <= 1'b1;
      else if (s_bready_i) b_pending_q <= 1'b0;
      if (s_arready_o) begin
        rd_pending_q <= 1'b1;
        rd_data_q <= rd_mux;
      end else if (s_rready_i) begin
        rd_pending_q <= 1'b0;
      end

      if (soft_reset) begin
        mm_cr_q <= 32'h0001_0000;
        s_cr_q <= 32'h0001_0000;
        mm_busy_q <= 1'b0;
        s_busy_q <= 1'b0;
        mm_err_q <= '0;
        s_err_q <= '0;
        mm_ioc_q <= 1'b0;
        s_ioc_q <= 1'b0;
        mm_erri_q <= 1'b0;
        s_erri_q <= 1'b0;
        mm_wr_ptr_q <= '0;
        mm_rd_ptr_q <= '0;
        mm_count_q <= '0;
        mm_words_left_q <= '0;
        mm_beats_left_q <= '0;
        mm_outstanding_q <= '0;
        mm_ar_pending_q <= 1'b0;
        mm_sub_q <= '0;
        s_wr_ptr_q <= '0;
        s_rd_ptr_q <= '0;
        s_count_q <= '0;
        s_last_in_fifo_q <= 1'b0;
        s_pack_q <= '0;
        s_pack_strb_q <= '0;
        s_sub_q <= '0;
        s_tlast_seen_q <= 1'b0;
        s_aw_pending_q <= 1'b0;
        s_w_active_q <= 1'b0;
        s_w_left_q <= '0;
        s_b_outstanding_q <= '0;
      end else begin
        // ---- register writes ----
        if (wr_en) begin
          unique case (wr_addr)
            7'h00: mm_cr_q <= s_wdata_i & 32'hFFFF_F0FB;
            7'h04: begin
              if (s_wdata_i[SrIocIrq]) mm_ioc_q <= 1'b0;
              if (s_wdata_i[SrErrIrq]) mm_erri_q <= 1'b0;
            end
            7'h18: mm_sa_q <= s_wdata_i;
            7'h30: s_cr_q <= s_wdata_i & 32'hFFFF_F0FB;
            7'h34: begin
              if (s_wdata_i[SrIocIrq]) s_ioc_q <= 1'b0;
              if (s_wdata_i[SrErrIrq]) s_erri_q <= 1'b0;
            end
            7'h48: s_da_q <= s_wdata_i;
            default: ;
          endcase
        end

        // ---- MM2S ----
        if (mm_start) begin
          mm_len_q <= mm_len_new;
          if (mm_start_bad) begin
            mm_err_q[0] <= 1'b1;
            mm_erri_q <= 1'b1;
            mm_cr_q[0] <= 1'b0;
          end else begin
            mm_busy_q <= 1'b1;
            mm_araddr_q <= mm_sa_q;
            mm_words_left_q <= 24'((mm_len_new + 26'd7) >> 3);
            mm_beats_left_q <= mm_len_new / 26'(Mm2sBytes);
            mm_sub_q <= '0;
          end
        end else begin
          if (mm_can_issue) begin
            mm_ar_pending_q <= 1'b1;
            mm_arlen_q <= {3'd0, mm_blen - 5'd1};
            mm_words_left_q <= mm_words_left_q - 24'(mm_blen);
            mm_outstanding_q <= mm_outstanding_q + (CntW + 1)'(mm_blen) - (CntW + 1)'(mm_r_take);
          end else if (mm_r_take) begin
            mm_outstanding_q <= mm_outstanding_q - 1'b1;
          end
          if (mm_ar_pending_q && m_arready_i) begin
            mm_ar_pending_q <= 1'b0;
            mm_araddr_q <= mm_araddr_q + {21'd0, mm_arlen_q + 8'd1, 3'd0};
          end
          if (mm_push) begin
            mm_fifo_q[mm_wr_ptr_q] <= m_rdata_i;
            mm_wr_ptr_q <= mm_wr_ptr_q + 1'b1;
          end
          if (mm_pop) mm_rd_ptr_q <= mm_rd_ptr_q + 1'b1;
          mm_count_q <= mm_count_q + CntW'(mm_push) - CntW'(mm_pop);
          if (mm_beat) begin
            mm_beats_left_q <= mm_beats_left_q - 26'd1;
            mm_sub_q <= mm_pop ? '0 : mm_sub_q + 1'b1;
            if (mm_beats_left_q == 26'd1) begin
              mm_busy_q <= 1'b0;
              mm_ioc_q <= 1'b1;
            end
          end
          if (mm_r_bad) begin
            if (m_rresp_i == 2'b11) mm_err_q[2] <= 1'b1;
            else mm_err_q[1] <= 1'b1;
            mm_erri_q <= 1'b1;
            mm_cr_q[0] <= 1'b0;
            mm_words_left_q <= '0;
          end
          // an errored transfer ends once its outstanding reads have drained
          if (mm_busy_q && mm_err_q != '0 && mm_outstanding_q == '0 && !mm_ar_pending_q) begin
            mm_busy_q <= 1'b0;
            mm_count_q <= '0;
            mm_rd_ptr_q <= mm_wr_ptr_q;
          end
        end

        // ---- S2MM ----
        if (s_start) begin
          s_len_q <= s_len_new;
          if (s_start_bad) begin
            s_err_q[0] <= 1'b1;
            s_erri_q <= 1'b1;
            s_cr_q[0] <= 1'b0;
          end else begin
            s_busy_q <= 1'b1;
            s_awaddr_q <= s_da_q;
            s_received_q <= '0;
            s_tlast_seen_q <= 1'b0;
            s_sub_q <= '0;
            s_pack_q <= '0;
            s_pack_strb_q <= '0;
          end
        end else begin
          if (s_beat) begin
            s_received_q <= s_received_q + 26'(S2mmBytes);
            if (s2mm_tlast_i) s_tlast_seen_q <= 1'b1;
            else if (s_beat_fills) begin
              // the packet is longer than the buffer
              s_err_q[0] <= 1'b1;
              s_erri_q <= 1'b1;
              s_cr_q[0] <= 1'b0;
            end
            if (s_word_done) begin
              s_pack_q <= '0;
              s_pack_strb_q <= '0;
              s_sub_q <= '0;
            end else begin
              s_pack_q <= s_word_data;
              s_pack_strb_q <= s_word_strb;
              s_sub_q <= s_sub_q + 1'b1;
            end
          end
          if (s_push) begin
            s_fifo_data_q[s_wr_ptr_q] <= s_word_data;
            s_fifo_strb_q[s_wr_ptr_q] <= s_word_strb;
            s_fifo_last_q[s_wr_ptr_q] <= s2mm_tlast_i || s_beat_fills;
            s_wr_ptr_q <= s_wr_ptr_q + 1'b1;
            if (s2mm_tlast_i || s_beat_fills) s_last_in_fifo_q <= 1'b1;
          end
          if (s_pop) begin
            s_rd_ptr_q <= s_rd_ptr_q + 1'b1;
            if (s_fifo_last_q[s_rd_ptr_q]) s_last_in_fifo_q <= 1'b0;
          end
          s_count_q <= s_count_q + CntW'(s_push) - CntW'(s_pop);

          if (s_can_issue) begin
            s_aw_pending_q <= 1'b1;
            s_awlen_q <= {3'd0, s_blen - 5'd1};
            s_w_active_q <= 1'b1;
            s_w_left_q <= s_blen;
          end
          if (s_aw_pending_q && m_awready_i) begin
            s_aw_pending_q <= 1'b0;
            s_awaddr_q <= s_awaddr_q + {21'd0, s_awlen_q + 8'd1, 3'd0};
          end
          if (s_w_beat) begin
            s_w_left_q <= s_w_left_q - 5'd1;
            if (s_w_left_q == 5'd1) s_w_active_q <= 1'b0;
          end
          s_b_outstanding_q <= s_b_outstanding_q + 5'(s_can_issue) - 5'(s_b_take);
          if (s_b_bad) begin
            if (m_bresp_i == 2'b11) s_err_q[2] <= 1'b1;
            else s_err_q[1] <= 1'b1;
            s_erri_q <= 1'b1;
            s_cr_q[0] <= 1'b0;
          end
          // done: everything up to TLAST written and acknowledged
          if (s_busy_q && s_count_q == '0 && !s_push && !s_aw_pending_q && !s_w_active_q &&
              s_b_outstanding_q == '0 && !s_b_take && (s_tlast_seen_q || s_err_q != '0)) begin
            s_busy_q <= 1'b0;
            if (s_err_q == '0) begin
              s_ioc_q <= 1'b1;
              s_len_q <= s_received_q;
            end
          end
        end
      end
    end
  end
endmodule
