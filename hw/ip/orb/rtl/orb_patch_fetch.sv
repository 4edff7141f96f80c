// orb_patch_fetch: the read side of orb_patch_accel. Reads the keypoint list, checks each keypoint against the
// level bounds, and reads its patch rows over the AXI read channels into one of two buffer slots (ping-pong: the
// patches of keypoint i+1 arrive while the compute side works on keypoint i).
//
// Requests (one AR per patch row, split where a row would cross a 4 KiB page; at most 6 beats):
//   mode 0 (Harris):   9 level rows of 2 words around (x - 4, y - 4)              -> buffer words {slot, 6r + j}
//   mode 1 (describe): 31 level rows of the radius-15 disc, only the words the row's disc span covers
//                      -> orb_moments on the fly (never stored);
//                      then 37 blurred rows around (x - 18, y - 18), only the words orb_brief_extent says any
//                      test of any bin can sample                                   -> buffer words {slot, 6r + j}
// Word j of a row is the 8-byte word j of the row counted from the 8-byte-aligned address at or below the patch's
// first column, so the compute side finds patch column c at byte (off + c) of the row with off = column & 7.
//
// Reads are in order (one AXI ID): a tag FIFO records, per burst, where its beats go. RREADY is always high: every
// beat has a home (the buffer, the moment pipeline, or keypoint-FIFO space reserved before the AR was issued).
// The keypoint list is read in bursts of up to 8 beats (16 records) into a 16-beat FIFO, ahead of use.
module orb_patch_fetch (
  input  logic        clk_i,
  input  logic        rst_i,
  // run (arguments stable from start_i to the end of the run; checked by the core)
  input  logic        start_i,
  input  logic        mode_i,
  input  logic [31:0] level_addr_i,
  input  logic [31:0] level_stride_i,
  input  logic [31:0] blur_addr_i,
  input  logic [31:0] blur_stride_i,
  input  logic [11:0] width_i,
  input  logic [11:0] height_i,
  input  logic [31:0] kp_addr_i,
  input  logic [31:0] kp_count_i,
  // AXI read channels
  output logic [31:0] m_araddr_o,
  output logic [7:0]  m_arlen_o,
  output logic        m_arvalid_o,
  input  logic        m_arready_i,
  input  logic [63:0] m_rdata_i,
  input  logic [1:0]  m_rresp_i,
  input  logic        m_rlast_i,
  input  logic        m_rvalid_i,
  output logic        m_rready_o,
  // buffer write port (both copies)
  output logic        buf_we_o,
  output logic [8:0]  buf_waddr_o,
  output logic [63:0] buf_wdata_o,
  // slots, handed to the compute side in order 0, 1, 0, ...
  output logic [1:0]  slot_full_o,
  output logic [1:0]  slot_bad_o,
  output logic [5:0]  slot_off_o,   // slot s at [3s +: 3]: (x - R) & 7 of the buffered patch (R = 4 or 18)
  output logic [63:0] slot_m10_o,   // slot s at [32s +: 32]
  output logic [63:0] slot_m01_o,
  input  logic        release_i,
  input  logic        release_slot_i,
  // status of this run
  output logic        bad_keypoint_o,
  output logic        rd_error_o
);

  localparam logic [1:0] KindKp = 2'd0, KindRaw = 2'd1, KindBuf = 2'd2;

  // Tag of one outstanding read burst.
  typedef struct packed {
    logic [1:0] kind;
    logic       slot;
    logic [5:0] row;
    logic [2:0] word;      // word index of the burst's first beat
    logic [2:0] off;       // raw rows: (x - 15) & 7 for the moment mask
    logic       last_kp;   // last burst of this keypoint: the slot's data is complete at its RLAST
    logic       last_raw;  // last raw burst of this keypoint: the moments end at its RLAST
    logic       odd;       // keypoint burst whose last beat carries one record
  } tag_t;
  localparam int unsigned TagW = 18;  // $bits(tag_t), spelled out for Yosys 0.23

  // ---------------------------------------------------------------- run state
  typedef enum logic [2:0] {FIdle, FPop, FMul1, FMul2, FMul3, FRows} state_e;
  state_e state_q;

  logic        mode_q;
  logic [31:0] kp_popped_q;
  logic        fill_slot_q;
  logic [11:0] x_q, y_q;
  logic [2:0]  off_l_q, off_b_q;  // (x - Rl) & 7, (x - 18) & 7
  logic [31:0] prod_q, row_addr_q, blur_row0_q;
  logic        phase_q;           // 0: level rows, 1: blurred rows
  logic [5:0]  row_q;
  logic        split_q;           // the second part of a row that crosses a page is pending
  logic [31:0] split_addr_q;
  logic [2:0]  split_word_q, split_beats_q;
  logic        bad_kp_q, rd_err_q;

  logic [1:0]  busy_q, data_q, mom_q, bad_q;
  logic [5:0]  off_q;
  logic [63:0] m10_q, m01_q;

  // ---------------------------------------------------------------- keypoint FIFO and its reads
  logic        kpf_push, kpf_pop, kpf_full, kpf_empty;
  logic [48:0] kpf_wdata, kpf_rdata;   // {second record valid, record 1 [47:24], record 0 [23:0]}
  logic        kp_sel_q;               // next record of the head entry
  logic [4:0]  kp_reserved_q;          // beats requested and not yet popped
  logic [31:0] kp_req_left_q;          // records not yet requested
  logic [31:0] kp_req_addr_q;

  logic [4:0] unused_kpf_count;
  prim_fifo_sync #(.DEPTH(16), .DW(49), .SyncReset(1'b1)) u_kp_fifo (
    .clk_i   (clk_i),
    .rst_ni  (!rst_i),
    .push_i  (kpf_push),
    .data_i  (kpf_wdata),
    .full_o  (kpf_full),
    .pop_i   (kpf_pop),
    .data_o  (kpf_rdata),
    .empty_o (kpf_empty),
    .count_o (unused_kpf_count)
  );

  // Next keypoint burst: up to 8 beats, within the page, as many as the records left need.
  logic [4:0]  kp_beats;
  logic [9:0]  kp_room;
  logic [31:0] kp_need;
  logic        kp_can_issue;
  always_comb begin
    kp_need = (kp_req_left_q + 32'd1) >> 1;
    kp_room = 10'd512 - {1'b0, kp_req_addr_q[11:3]};
    kp_beats = 5'd8;
    if (kp_need < 32'd8) kp_beats = kp_need[4:0];
    if (10'(kp_beats) > kp_room) kp_beats = kp_room[4:0];
  end
  assign kp_can_issue = kp_req_left_q != 32'd0 && kp_reserved_q + kp_beats <= 5'd16;

  // ---------------------------------------------------------------- row requests
  // Column span (in patch columns) of the current row, and its words.
  logic [5:0] blur_lo, blur_hi;
  orb_brief_extent u_extent (.row_i(row_q), .lo_o(blur_lo), .hi_o(blur_hi));

  logic [5:0] first_byte, last_byte, last_row;
  logic [2:0] row_j0, row_j1;
  logic       last_phase;
  logic [3:0] row_av, um;  // the moments disc's half-width on this raw row
  assign row_av = (row_q[4:0] >= 5'd15) ? 4'(row_q[4:0] - 5'd15) : 4'(5'd15 - row_q[4:0]);
  orb_moments_umax u_umax (.av_i(row_av), .umax_o(um));
  always_comb begin
    if (!mode_q) begin
      first_byte = {3'b000, off_l_q};
      last_byte = {3'b000, off_l_q} + 6'd8;
      last_row = 6'd8;
      last_phase = 1'b1;
    end else if (!phase_q) begin
      first_byte = {3'b000, off_l_q} + 6'd15 - {2'b00, um};
      last_byte = {3'b000, off_l_q} + 6'd15 + {2'b00, um};
      last_row = 6'd30;
      last_phase = 1'b0;
    end else begin
      first_byte = {3'b000, off_b_q} + blur_lo;
      last_byte = {3'b000, off_b_q} + blur_hi;
      last_row = 6'd36;
      last_phase = 1'b1;
    end
    row_j0 = first_byte[5:3];
    row_j1 = last_byte[5:3];
  end
  // Only the word index of the span ends matters; the FIFO never fills (its space is reserved before each read).
  logic unused_fetch;
  assign unused_fetch = ^{first_byte[2:0], last_byte[2:0], kpf_full};

  // The burst the row (or its pending second part) asks for now.
  logic [31:0] req_addr;
  logic [2:0]  req_word, req_beats, row_beats, first_part;
  logic [9:0]  row_room;
  logic        req_split, req_ends_row;
  always_comb begin
    row_beats = row_j1 - row_j0 + 3'd1;
    if (split_q) begin
      req_addr = split_addr_q;
      req_word = split_word_q;
      req_beats = split_beats_q;
      req_split = 1'b0;
      first_part = split_beats_q;
      row_room = '0;
    end else begin
      req_addr = row_addr_q + {26'd0, row_j0, 3'b000};
      req_word = row_j0;
      row_room = 10'd512 - {1'b0, req_addr[11:3]};
      req_split = 10'(row_beats) > row_room;
      first_part = req_split ? row_room[2:0] : row_beats;
      req_beats = first_part;
    end
    req_ends_row = !req_split;
  end

  logic row_req_valid;
  assign row_req_valid = state_q == FRows;

  // ---------------------------------------------------------------- AR register
  logic        ar_valid_q;
  logic [31:0] ar_addr_q;
  logic [7:0]  ar_len_q;
  logic        ar_free, load_kp, load_row;
  logic        tagf_push, tagf_pop, tagf_full, tagf_empty;
  tag_t        tag_new, tag_head;
  logic [TagW-1:0] tag_head_bits;

  assign ar_free = !ar_valid_q || m_arready_i;
  assign load_kp = ar_free && !tagf_full && kp_can_issue && state_q != FIdle;
  assign load_row = ar_free && !tagf_full && !load_kp && row_req_valid;
  assign tagf_push = load_kp || load_row;

  logic final_row;
  assign final_row = req_ends_row && row_q == last_row;

  always_comb begin
    tag_new = '0;
    if (load_kp) begin
      tag_new.kind = KindKp;
      tag_new.odd = kp_req_left_q < {26'd0, kp_beats, 1'b0};
    end else begin
      tag_new.kind = (mode_q && !phase_q) ? KindRaw : KindBuf;
      tag_new.slot = fill_slot_q;
      tag_new.row = row_q;
      tag_new.word = req_word;
      tag_new.off = off_l_q;
      tag_new.last_kp = final_row && last_phase;
      tag_new.last_raw = final_row && mode_q && !phase_q;
    end
  end

  logic [4:0] unused_tagf_count;
  prim_fifo_sync #(.DEPTH(16), .DW(TagW), .SyncReset(1'b1)) u_tag_fifo (
    .clk_i   (clk_i),
    .rst_ni  (!rst_i),
    .push_i  (tagf_push),
    .data_i  (tag_new),
    .full_o  (tagf_full),
    .pop_i   (tagf_pop),
    .data_o  (tag_head_bits),
    .empty_o (tagf_empty),
    .count_o (unused_tagf_count)
  );
  assign tag_head = tag_head_bits;

  assign m_arvalid_o = ar_valid_q;
  assign m_araddr_o = ar_addr_q;
  assign m_arlen_o = ar_len_q;

  // ---------------------------------------------------------------- R side
  logic       r_fire, r_first_q;
  logic [2:0] r_word_q, r_word;
  assign m_rready_o = 1'b1;
  assign r_fire = m_rvalid_i && !tagf_empty;
  assign r_word = r_first_q ? tag_head.word : r_word_q;
  assign tagf_pop = r_fire && m_rlast_i;

  assign kpf_push = r_fire && tag_head.kind == KindKp;
  assign kpf_wdata = {!(tag_head.odd && m_rlast_i), m_rdata_i[55:32], m_rdata_i[23:0]};

  // The buffer write is registered (the address adder after the tag FIFO's read is the longest path otherwise);
  // a slot is marked complete from this stage, so its last word is in the RAM before the compute side can read.
  logic        bw_valid_q, bw_last_q, bw_slot_q;
  logic [8:0]  bw_addr_q;
  logic [63:0] bw_data_q;
  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      bw_valid_q <= 1'b0;
      bw_last_q <= 1'b0;
      bw_slot_q <= 1'b0;
      bw_addr_q <= '0;
      bw_data_q <= '0;
    end else begin
      bw_valid_q <= r_fire && tag_head.kind == KindBuf;
      bw_last_q <= r_fire && tag_head.kind == KindBuf && tag_head.last_kp && m_rlast_i;
      bw_slot_q <= tag_head.slot;
      bw_addr_q <= {tag_head.slot, 8'({tag_head.row, 2'b00} + {1'b0, tag_head.row, 1'b0} + {5'd0, r_word})};
      bw_data_q <= m_rdata_i;
    end
  end
  assign buf_we_o = bw_valid_q;
  assign buf_waddr_o = bw_addr_q;
  assign buf_wdata_o = bw_data_q;

  logic       mom_done, mom_slot;
  logic [31:0] mom_m10, mom_m01;
  orb_moments u_moments (
    .clk_i   (clk_i),
    .rst_i   (rst_i),
    .valid_i (r_fire && tag_head.kind == KindRaw),
    .data_i  (m_rdata_i),
    .row_i   (tag_head.row[4:0]),
    .word_i  (r_word),
    .off_i   (tag_head.off),
    .last_i  (tag_head.last_raw && m_rlast_i),
    .slot_i  (tag_head.slot),
    .done_o  (mom_done),
    .slot_o  (mom_slot),
    .m10_o   (mom_m10),
    .m01_o   (mom_m01)
  );

  // ---------------------------------------------------------------- keypoint pop and bounds
  logic [23:0] kp_rec;
  logic [11:0] kp_x, kp_y;
  logic [12:0] radius;
  logic        kp_bad, pop_kp;
  assign kp_rec = kp_sel_q ? kpf_rdata[47:24] : kpf_rdata[23:0];
  assign kp_x = kp_rec[11:0];
  assign kp_y = kp_rec[23:12];
  assign radius = mode_q ? 13'(orb_patch_reg_pkg::BriefRadius) : 13'(orb_patch_reg_pkg::HarrisRadius);
  assign kp_bad = {1'b0, kp_x} < radius || {1'b0, kp_y} < radius ||
                  {1'b0, kp_x} + radius >= {1'b0, width_i} || {1'b0, kp_y} + radius >= {1'b0, height_i};
  assign pop_kp = state_q == FPop && !kpf_empty && !busy_q[fill_slot_q] && kp_popped_q != kp_count_i;
  // The head entry leaves the FIFO after its last record.
  assign kpf_pop = pop_kp && (kp_sel_q || !kpf_rdata[48]);

  logic [11:0] rl;           // radius of the level rows: 4 (Harris) or 15 (disc)
  logic [11:0] x_lvl, x_blur;
  assign rl = mode_q ? 12'(orb_patch_reg_pkg::MomentRadius) : 12'(orb_patch_reg_pkg::HarrisRadius);
  assign x_lvl = x_q - rl;
  assign x_blur = x_q - 12'(orb_patch_reg_pkg::BriefRadius);

  // One 12x32 multiplier for the two row-0 addresses of a keypoint.
  logic [11:0] mul_a;
  logic [31:0] mul_b;
  assign mul_a = (state_q == FMul1) ? y_q - rl : y_q - 12'(orb_patch_reg_pkg::BriefRadius);
  assign mul_b = (state_q == FMul1) ? level_stride_i : blur_stride_i;

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      state_q <= FIdle;
      mode_q <= 1'b0;
      kp_popped_q <= '0;
      fill_slot_q <= 1'b0;
      x_q <= '0;
      y_q <= '0;
      off_l_q <= '0;
      off_b_q <= '0;
      prod_q <= '0;
      row_addr_q <= '0;
      blur_row0_q <= '0;
      phase_q <= 1'b0;
      row_q <= '0;
      split_q <= 1'b0;
      split_addr_q <= '0;
      split_word_q <= '0;
      split_beats_q <= '0;
      bad_kp_q <= 1'b0;
      rd_err_q <= 1'b0;
      busy_q <= '0;
      data_q <= '0;
      mom_q <= '0;
      bad_q <= '0;
      off_q <= '0;
      m10_q <= '0;
      m01_q <= '0;
      kp_sel_q <= 1'b0;
      kp_reserved_q <= '0;
      kp_req_left_q <= '0;
      kp_req_addr_q <= '0;
      ar_valid_q <= 1'b0;
      ar_addr_q <= '0;
      ar_len_q <= '0;
      r_first_q <= 1'b1;
      r_word_q <= '0;
    end else begin
      // AR register
      if (load_kp) begin
        ar_valid_q <= 1'b1;
        ar_addr_q <= kp_req_addr_q;
        ar_len_q <= {3'd0, kp_beats - 5'd1};
        kp_req_addr_q <= kp_req_addr_q + {24'd0, kp_beats, 3'b000};
        kp_req_left_q <= (kp_req_left_q > {26'd0, kp_beats, 1'b0}) ? kp_req_left_q - {26'd0, kp_beats, 1'b0} : 32'd0;
      end else if (load_row) begin
        ar_valid_q <= 1'b1;
        ar_addr_q <= req_addr;
        ar_len_q <= {5'd0, req_beats - 3'd1};
      end else if (m_arready_i) begin
        ar_valid_q <= 1'b0;
      end
      kp_reserved_q <= kp_reserved_q + (load_kp ? kp_beats : 5'd0) - {4'd0, kpf_pop};

      // R side
      if (r_fire) begin
        r_first_q <= m_rlast_i;
        r_word_q <= r_word + 3'd1;
        if (m_rresp_i != 2'b00) rd_err_q <= 1'b1;
      end
      if (bw_last_q) data_q[bw_slot_q] <= 1'b1;
      if (mom_done) begin
        mom_q[mom_slot] <= 1'b1;
        if (mom_slot) begin
          m10_q[63:32] <= mom_m10;
          m01_q[63:32] <= mom_m01;
        end else begin
          m10_q[31:0] <= mom_m10;
          m01_q[31:0] <= mom_m01;
        end
      end
      if (release_i) begin
        busy_q[release_slot_i] <= 1'b0;
        data_q[release_slot_i] <= 1'b0;
        mom_q[release_slot_i] <= 1'b0;
        bad_q[release_slot_i] <= 1'b0;
      end

      if (pop_kp) kp_sel_q <= kpf_pop ? 1'b0 : 1'b1;

      unique case (state_q)
        FIdle: begin
          if (start_i) begin
            state_q <= FPop;
            mode_q <= mode_i;
            kp_popped_q <= '0;
            fill_slot_q <= 1'b0;
            bad_kp_q <= 1'b0;
            rd_err_q <= 1'b0;
            kp_req_left_q <= kp_count_i;
            kp_req_addr_q <= kp_addr_i;
            kp_sel_q <= 1'b0;
          end
        end
        FPop: begin
          if (pop_kp) begin
            kp_popped_q <= kp_popped_q + 32'd1;
            busy_q[fill_slot_q] <= 1'b1;
            if (kp_bad) begin
              // No patch: the compute side writes a zero record.
              bad_kp_q <= 1'b1;
              bad_q[fill_slot_q] <= 1'b1;
              data_q[fill_slot_q] <= 1'b1;
              mom_q[fill_slot_q] <= 1'b1;
              fill_slot_q <= !fill_slot_q;
            end else begin
              x_q <= kp_x;
              y_q <= kp_y;
              state_q <= FMul1;
            end
          end else if (kp_popped_q == kp_count_i) begin
            state_q <= FIdle;
          end
        end
        FMul1: begin
          prod_q <= 32'(mul_a * mul_b);
          off_l_q <= x_lvl[2:0];
          off_b_q <= x_blur[2:0];
          if (fill_slot_q) off_q[5:3] <= mode_q ? x_blur[2:0] : x_lvl[2:0];
          else off_q[2:0] <= mode_q ? x_blur[2:0] : x_lvl[2:0];
          state_q <= FMul2;
        end
        FMul2: begin
          row_addr_q <= level_addr_i + prod_q + {20'd0, x_lvl[11:3], 3'b000};
          prod_q <= 32'(mul_a * mul_b);
          state_q <= FMul3;
        end
        FMul3: begin
          blur_row0_q <= blur_addr_i + prod_q + {20'd0, x_blur[11:3], 3'b000};
          phase_q <= 1'b0;
          row_q <= '0;
          split_q <= 1'b0;
          state_q <= FRows;
        end
        FRows: begin
          if (load_row) begin
            if (req_split) begin
              split_q <= 1'b1;
              split_addr_q <= req_addr + {26'd0, first_part, 3'b000};
              split_word_q <= req_word + first_part;
              split_beats_q <= row_beats - first_part;
            end else begin
              split_q <= 1'b0;
              if (row_q == last_row) begin
                if (last_phase) begin
                  fill_slot_q <= !fill_slot_q;
                  state_q <= FPop;
                end else begin
                  phase_q <= 1'b1;
                  row_q <= '0;
                  row_addr_q <= blur_row0_q;
                end
              end else begin
                row_q <= row_q + 6'd1;
                row_addr_q <= row_addr_q + (phase_q ? blur_stride_i : level_stride_i);
              end
            end
          end
        end
        default: state_q <= FIdle;
      endcase
    end
  end

  for (genvar s = 0; s < 2; s++) begin : g_slot
    assign slot_full_o[s] = busy_q[s] && data_q[s] && (mom_q[s] || !mode_q);
  end
  assign slot_bad_o = bad_q;
  assign slot_off_o = off_q;
  assign slot_m10_o = m10_q;
  assign slot_m01_o = m01_q;
  assign bad_keypoint_o = bad_kp_q;
  assign rd_error_o = rd_err_q;

endmodule
