// Exact k-NN core of match_accel: loads the train set into on-chip memory from the input stream, then takes the
// queries in batches of Lanes (one query per lane), broadcasts every train descriptor past all lanes, and streams
// out k {distance, train index} beats per query. See docs/kernels/match.md for the stream format and cycle model.
module match_core #(
  parameter int unsigned Lanes      = 32,
  parameter int unsigned TrainWords = 4096   // 256-bit words of train memory (= Hamming descriptors)
) (
  input  logic        clk_i,
  input  logic        rst_ni,

  // Run control (ap_ctrl_hs semantics are handled in match_accel).
  input  logic        start_i,
  output logic        busy_o,
  output logic        done_o,        // one-cycle pulse at the end of a run (also after a parameter error)
  input  logic [31:0] n_train_i,
  input  logic [31:0] n_query_i,
  input  logic [31:0] k_i,
  input  logic [31:0] metric_i,
  input  logic [31:0] dims_i,
  input  logic [31:0] train_base_i,
  input  logic [31:0] flags_i,
  output logic [31:0] status_o,      // error bits of the last run (see match.regs.json)
  output logic [31:0] cycles_o,      // cycles of the last run, start to done

  // Input stream: train words (unless flags.keep_train), then query words; 64-bit little-endian bytes.
  input  logic [63:0] in_tdata_i,
  input  logic        in_tvalid_i,
  output logic        in_tready_o,
  input  logic        in_tlast_i,
  // Output stream: per query, k beats {distance[63:32], train index[31:0]}; TLAST on the run's last beat.
  output logic [63:0] out_tdata_o,
  output logic        out_tvalid_o,
  input  logic        out_tready_i,
  output logic        out_tlast_o,
  output logic [0:0]  out_tuser_o    // first beat (rank 0) of a query
);

  localparam int unsigned TrainWords64 = 4 * TrainWords;
  localparam int unsigned MemAw  = $clog2(TrainWords);
  localparam int unsigned IdxW   = $clog2(TrainWords64) + 1;  // holds a count up to TrainWords64
  localparam int unsigned DistW  = 26;
  localparam int unsigned LaneSelW = $clog2(Lanes);
  localparam int unsigned LaneW  = LaneSelW + 1;
  localparam int unsigned MaxL2Dims = 352;
  localparam int unsigned Pipe   = 4;                          // cycles from read issue to a settled k-best list

  // Status bits (match.regs.json STATUS).
  localparam int unsigned ErrNTrain   = 0;  // n_train == 0 and no kept train set
  localparam int unsigned ErrNQuery   = 1;  // n_query == 0
  localparam int unsigned ErrK        = 2;  // k outside 1..4
  localparam int unsigned ErrMetric   = 3;  // metric not 0 (Hamming) or 1 (squared L2)
  localparam int unsigned ErrDims     = 4;  // Hamming: dims outside 1..32; L2: outside 1..352
  localparam int unsigned ErrTooLarge = 5;  // n_train * words per descriptor exceeds the on-chip train memory
  localparam int unsigned ErrNoTrain  = 6;  // keep_train without a train set of the same metric and dims
  localparam int unsigned ErrFraming  = 7;  // input TLAST missing on the last word or early (data still used)

  typedef enum logic [2:0] {
    StIdle, StCheck, StLoadTrain, StLoadQuery, StScan, StDrain, StEmit, StDone
  } state_e;

  state_e state_q, state_d;

  // Run parameters, captured at start.
  logic [31:0] n_train_q, n_query_q, base_q;
  logic [2:0]  k_q;
  logic        l2_q;
  logic [5:0]  words_q;       // 64-bit words per descriptor on the stream (Hamming: 4)
  logic        keep_q;
  logic [31:0] status_q;
  logic [31:0] cycles_q, cycle_cnt_q;
  // What the train memory holds (for keep_train).
  logic        have_train_q;
  logic        train_l2_q;
  logic [8:0]  train_dims_q;
  logic [31:0] train_n_q;
  logic [8:0]  dims_q;

  // Counters.
  logic [IdxW+5:0]  word_cnt_q;   // 64-bit words loaded (train) or index of the train word being read (L2)
  logic [31:0]      q_done_q;     // queries finished before this batch
  logic [LaneW-1:0] batch_q;      // queries in this batch
  logic [LaneW-1:0] lane_q;       // LOAD_Q: lane being written; EMIT: lane being emitted
  logic [5:0]       qword_q;      // LOAD_Q: word within the query; SCAN: word within the train descriptor
  logic [IdxW-1:0]  t_q;          // SCAN: train row
  logic [2:0]       rank_q;       // EMIT
  logic [2:0]       drain_q;
  logic             in_tlast_seen_q;

  // ----------------------------------------------------------------------------------------------------------
  // Parameter check (combinational on the registered parameters, used in StCheck).
  logic [5:0]  words_d;
  logic [37:0] train_words_needed;
  logic [31:0] err_d;
  always_comb begin
    words_d = (metric_i == 32'd1) ? 6'((dims_i[8:0] + 9'd7) >> 3) : 6'd4;
    err_d = '0;
    if (n_query_i == 32'd0) err_d[ErrNQuery] = 1'b1;
    if (k_i == 32'd0 || k_i > 32'd4) err_d[ErrK] = 1'b1;
    if (metric_i > 32'd1) err_d[ErrMetric] = 1'b1;
    if (dims_i == 32'd0 || (metric_i == 32'd0 && dims_i > 32'd32) ||
        (metric_i != 32'd0 && dims_i > 32'(MaxL2Dims))) err_d[ErrDims] = 1'b1;
    if (flags_i[0]) begin
      if (!have_train_q || train_l2_q != (metric_i == 32'd1) || 32'(train_dims_q) != dims_i) begin
        err_d[ErrNoTrain] = 1'b1;
      end
    end else if (n_train_i == 32'd0) begin
      err_d[ErrNTrain] = 1'b1;
    end
  end
  assign train_words_needed = 38'(n_train_q) * 38'(words_q);

  // ----------------------------------------------------------------------------------------------------------
  // Train memory: four 64-bit banks, so that L2 loads write one word per beat and Hamming reads 256 bits.
  logic             mem_we;
  logic [IdxW+5:0]  mem_waddr64;
  logic             mem_re;
  logic [MemAw-1:0] mem_raddr;
  logic [255:0]     mem_rdata;
  for (genvar b = 0; b < 4; b++) begin : g_tbank
    logic [63:0] mem [TrainWords];
    logic [63:0] rdata_q;
    always_ff @(posedge clk_i) begin
      if (mem_we && mem_waddr64[1:0] == 2'(b)) mem[mem_waddr64[MemAw+1:2]] <= in_tdata_i;
      if (mem_re) rdata_q <= mem[mem_raddr];
    end
    assign mem_rdata[64*b +: 64] = rdata_q;
  end

  // ----------------------------------------------------------------------------------------------------------
  // Scan sideband: issue (cycle 0) -> memory output / lane stage A input (1) -> stage A reg (2) -> part (3).
  logic             s_valid_q [3];
  logic             s_first_q [3];
  logic             s_last_q  [3];
  logic [IdxW-1:0]  s_idx_q   [3];
  logic [1:0]       s1_tsel_q;
  logic [5:0]       s1_qword_q;
  logic             issue, issue_first, issue_last;
  logic [IdxW+5:0]  issue_addr64;

  assign issue       = (state_q == StScan);
  assign issue_first = (qword_q == 6'd0);
  assign issue_last  = !l2_q || (qword_q == words_q - 6'd1);
  assign issue_addr64 = word_cnt_q;

  assign mem_re    = issue;
  assign mem_raddr = l2_q ? MemAw'(issue_addr64 >> 2) : MemAw'(t_q);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      for (int i = 0; i < 3; i++) begin
        s_valid_q[i] <= 1'b0;
        s_first_q[i] <= 1'b0;
        s_last_q[i]  <= 1'b0;
        s_idx_q[i]   <= '0;
      end
      s1_tsel_q  <= '0;
      s1_qword_q <= '0;
    end else begin
      s_valid_q[0] <= issue;
      s_first_q[0] <= issue_first;
      s_last_q[0]  <= issue_last;
      s_idx_q[0]   <= t_q;
      s1_tsel_q    <= issue_addr64[1:0];
      s1_qword_q   <= l2_q ? qword_q : 6'd0;
      for (int i = 1; i < 3; i++) begin
        s_valid_q[i] <= s_valid_q[i-1];
        s_first_q[i] <= s_first_q[i-1];
        s_last_q[i]  <= s_last_q[i-1];
        s_idx_q[i]   <= s_idx_q[i-1];
      end
    end
  end

  // ----------------------------------------------------------------------------------------------------------
  // Shared L2 datapath: the train word of cycle 1, the byte products of lane pairs, and the norm unit.
  logic [63:0] t_l2;
  assign t_l2 = mem_rdata[64*s1_tsel_q +: 64];

  logic                 q_we;
  logic                 kb_init;
  logic [63:0]          lane_q_l2 [Lanes];
  logic [8*16-1:0]      lane_prod [Lanes];
  logic [4*DistW-1:0]   lane_dist [Lanes];
  logic [4*IdxW-1:0]    lane_idx  [Lanes];

  // Two lanes share one DSP48 per byte: (qb * 2^17 + qa) * t = qa*t + (qb*t) * 2^17, and qa*t < 2^16 keeps the
  // two products apart.
  for (genvar p = 0; p < Lanes / 2; p++) begin : g_pair
    for (genvar i = 0; i < 8; i++) begin : g_byte
      logic [24:0] packed_q;
      logic [32:0] prod_q;
      assign packed_q = {lane_q_l2[2*p+1][8*i +: 8], 9'd0, lane_q_l2[2*p][8*i +: 8]};
      always_ff @(posedge clk_i) begin
        prod_q <= 33'(packed_q) * 33'(t_l2[8*i +: 8]);
      end
      assign lane_prod[2*p][16*i +: 16]   = prod_q[15:0];
      assign lane_prod[2*p+1][16*i +: 16] = prod_q[32:17];
      logic unused_prod;
      assign unused_prod = prod_q[16];
    end
  end

  // Norm unit: sum of squared bytes of one row, word by word. Queries pass it while they load (giving |q|^2,
  // written into their lane), train rows while they are scanned (giving |t|^2 for all lanes at once).
  logic             ld_valid_q [3];
  logic             ld_first_q [3];
  logic             ld_last_q  [3];
  logic [LaneW-1:0] ld_lane_q  [3];
  logic [63:0]      ld_word_q;
  logic [63:0]      nu_in;
  logic [15:0]      nu_sq_q [8];
  logic [18:0]      nu_sum_q;
  logic [24:0]      nu_acc_q, nu_row;
  logic             nu_first3, nu_valid3;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      for (int i = 0; i < 3; i++) begin
        ld_valid_q[i] <= 1'b0;
        ld_first_q[i] <= 1'b0;
        ld_last_q[i]  <= 1'b0;
        ld_lane_q[i]  <= '0;
      end
    end else begin
      ld_valid_q[0] <= q_we;
      ld_first_q[0] <= qword_q == 6'd0;
      ld_last_q[0]  <= qword_q == words_q - 6'd1;
      ld_lane_q[0]  <= lane_q;
      for (int i = 1; i < 3; i++) begin
        ld_valid_q[i] <= ld_valid_q[i-1];
        ld_first_q[i] <= ld_first_q[i-1];
        ld_last_q[i]  <= ld_last_q[i-1];
        ld_lane_q[i]  <= ld_lane_q[i-1];
      end
    end
  end

  assign nu_in = ld_valid_q[0] ? ld_word_q : t_l2;
  always_ff @(posedge clk_i) begin
    ld_word_q <= in_tdata_i;
    for (int i = 0; i < 8; i++) nu_sq_q[i] <= 16'(nu_in[8*i +: 8]) * 16'(nu_in[8*i +: 8]);
    nu_sum_q <= ((19'(nu_sq_q[0]) + 19'(nu_sq_q[1])) + (19'(nu_sq_q[2]) + 19'(nu_sq_q[3]))) +
                ((19'(nu_sq_q[4]) + 19'(nu_sq_q[5])) + (19'(nu_sq_q[6]) + 19'(nu_sq_q[7])));
    if (nu_valid3) nu_acc_q <= nu_row;
  end
  assign nu_valid3 = ld_valid_q[2] || s_valid_q[2];
  assign nu_first3 = ld_valid_q[2] ? ld_first_q[2] : s_first_q[2];
  assign nu_row    = (nu_first3 ? 25'd0 : nu_acc_q) + 25'(nu_sum_q);

  // ----------------------------------------------------------------------------------------------------------
  // Lanes.
  for (genvar l = 0; l < Lanes; l++) begin : g_lane
    match_lane #(
      .IdxW  (IdxW),
      .DistW (DistW)
    ) u_lane (
      .clk_i,
      .q_we_i    (q_we && lane_q == LaneW'(l)),
      .q_waddr_i (qword_q),
      .q_wdata_i (in_tdata_i),
      .qn_we_i   (ld_valid_q[2] && ld_last_q[2] && ld_lane_q[2] == LaneW'(l)),
      .qn_i      (nu_row),
      .l2_i      (l2_q),
      .t_word_i  (mem_rdata),
      .q_word_i  (s1_qword_q),
      .q_l2_o    (lane_q_l2[l]),
      .prod_i    (lane_prod[l]),
      .c_valid_i (s_valid_q[2]),
      .c_first_i (s_first_q[2]),
      .c_last_i  (s_last_q[2]),
      .c_idx_i   (s_idx_q[2]),
      .c_tn_i    (nu_row),
      .kb_init_i (kb_init),
      .k_i       (k_q),
      .kb_dist_o (lane_dist[l]),
      .kb_idx_o  (lane_idx[l])
    );
  end

  // ----------------------------------------------------------------------------------------------------------
  // Output register (one beat; refilled in the cycle it drains).
  logic        out_valid_q, out_last_q, out_first_q;
  logic [63:0] out_data_q;
  logic        emit_fire;
  logic [DistW-1:0] emit_dist;
  logic [IdxW-1:0]  emit_idx;
  logic [4*DistW-1:0] emit_lane_dist;
  logic [4*IdxW-1:0]  emit_lane_idx;
  logic        emit_last;

  assign emit_lane_dist = lane_dist[lane_q[LaneSelW-1:0]];
  assign emit_lane_idx  = lane_idx[lane_q[LaneSelW-1:0]];
  assign emit_dist = emit_lane_dist[DistW*rank_q[1:0] +: DistW];
  assign emit_idx  = emit_lane_idx[IdxW*rank_q[1:0] +: IdxW];
  assign emit_fire = (state_q == StEmit) && (!out_valid_q || out_tready_i);
  assign emit_last = (rank_q == k_q - 3'd1) && (lane_q == batch_q - LaneW'(1)) &&
                     (q_done_q + 32'(batch_q) == n_query_q);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      out_valid_q <= 1'b0;
      out_last_q  <= 1'b0;
      out_first_q <= 1'b0;
      out_data_q  <= '0;
    end else if (emit_fire) begin
      out_valid_q <= 1'b1;
      out_last_q  <= emit_last;
      out_first_q <= rank_q == 3'd0;
      if (emit_dist == '1) out_data_q <= '1;  // no neighbour: {kNoDistance, -1}
      else out_data_q <= {32'(emit_dist), base_q + 32'(emit_idx)};
    end else if (out_tready_i) begin
      out_valid_q <= 1'b0;
      out_last_q  <= 1'b0;
    end
  end
  assign out_tdata_o  = out_data_q;
  assign out_tvalid_o = out_valid_q;
  assign out_tlast_o  = out_last_q;
  assign out_tuser_o  = out_first_q;

  // ----------------------------------------------------------------------------------------------------------
  // Control.
  logic in_fire;
  assign in_tready_o = (state_q == StLoadTrain) || (state_q == StLoadQuery);
  assign in_fire     = in_tready_o && in_tvalid_i;
  assign mem_we      = (state_q == StLoadTrain) && in_tvalid_i;
  assign mem_waddr64 = word_cnt_q;
  assign q_we        = (state_q == StLoadQuery) && in_tvalid_i;
  assign kb_init     = (state_q == StLoadQuery);

  logic [31:0] remaining;
  assign remaining = n_query_q - q_done_q;

  logic load_train_last, load_query_last, scan_last, emit_done;
  assign load_train_last = 38'(word_cnt_q) == train_words_needed - 38'd1;
  assign load_query_last = (lane_q == batch_q - LaneW'(1)) && (qword_q == words_q - 6'd1);
  assign scan_last       = (32'(t_q) == n_train_q - 32'd1) && issue_last;
  assign emit_done       = emit_fire && emit_last;

  always_comb begin
    state_d = state_q;
    unique case (state_q)
      StIdle:      if (start_i) state_d = StCheck;
      StCheck:     begin
        if (status_q[6:0] != '0) state_d = StDone;
        else if (train_words_needed > 38'(TrainWords64) && !keep_q) state_d = StDone;
        else if (keep_q) state_d = StLoadQuery;
        else state_d = StLoadTrain;
      end
      StLoadTrain: if (in_fire && load_train_last) state_d = StLoadQuery;
      StLoadQuery: if (in_fire && load_query_last) state_d = StScan;
      StScan:      if (scan_last) state_d = StDrain;
      StDrain:     if (drain_q == 3'(Pipe - 1)) state_d = StEmit;
      StEmit:      begin
        if (emit_fire && rank_q == k_q - 3'd1 && lane_q == batch_q - LaneW'(1)) begin
          state_d = (q_done_q + 32'(batch_q) == n_query_q) ? StDone : StLoadQuery;
        end
      end
      StDone:      if (!out_valid_q) state_d = StIdle;  // done means "every result beat delivered"
      default:     state_d = StIdle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q       <= StIdle;
      n_train_q     <= '0;
      n_query_q     <= '0;
      base_q        <= '0;
      k_q           <= 3'd1;
      l2_q          <= 1'b0;
      words_q       <= 6'd4;
      dims_q        <= '0;
      keep_q        <= 1'b0;
      status_q      <= '0;
      cycles_q      <= '0;
      cycle_cnt_q   <= '0;
      have_train_q  <= 1'b0;
      train_l2_q    <= 1'b0;
      train_dims_q  <= '0;
      train_n_q     <= '0;
      word_cnt_q    <= '0;
      q_done_q      <= '0;
      batch_q       <= '0;
      lane_q        <= '0;
      qword_q       <= '0;
      t_q           <= '0;
      rank_q        <= '0;
      drain_q       <= '0;
      in_tlast_seen_q <= 1'b0;
    end else begin
      state_q <= state_d;
      if (state_q != StIdle) cycle_cnt_q <= cycle_cnt_q + 32'd1;

      unique case (state_q)
        StIdle: begin
          if (start_i) begin
            n_train_q   <= n_train_i;
            n_query_q   <= n_query_i;
            base_q      <= train_base_i;
            k_q         <= 3'(k_i[2:0]);
            l2_q        <= metric_i == 32'd1;
            words_q     <= words_d;
            dims_q      <= dims_i[8:0];
            keep_q      <= flags_i[0];
            status_q    <= err_d;
            cycle_cnt_q <= 32'd1;
            in_tlast_seen_q <= 1'b0;
          end
        end
        StCheck: begin
          word_cnt_q <= '0;
          q_done_q   <= '0;
          lane_q     <= '0;
          qword_q    <= '0;
          batch_q    <= (n_query_q > 32'(Lanes)) ? LaneW'(Lanes) : LaneW'(n_query_q);
          if (keep_q) begin
            n_train_q <= train_n_q;
          end else if (status_q[6:0] == '0 && train_words_needed > 38'(TrainWords64)) begin
            status_q[ErrTooLarge] <= 1'b1;
          end
          if (status_q[6:0] == '0 && !keep_q && train_words_needed <= 38'(TrainWords64)) begin
            // The old train image is overwritten from here on.
            have_train_q <= 1'b0;
          end
        end
        StLoadTrain: begin
          if (in_fire) begin
            word_cnt_q <= word_cnt_q + 1'b1;
            if (in_tlast_i) status_q[ErrFraming] <= 1'b1;  // TLAST belongs to the last query word
            if (load_train_last) begin
              have_train_q <= 1'b1;
              train_l2_q   <= l2_q;
              train_dims_q <= dims_q;
              train_n_q    <= n_train_q;
            end
          end
        end
        StLoadQuery: begin
          if (in_fire) begin
            if (in_tlast_i != (load_query_last && remaining == 32'(batch_q))) begin
              status_q[ErrFraming] <= 1'b1;
            end
            if (qword_q == words_q - 6'd1) begin
              qword_q <= '0;
              lane_q  <= lane_q + LaneW'(1);
            end else begin
              qword_q <= qword_q + 6'd1;
            end
            if (load_query_last) begin
              t_q        <= '0;
              qword_q    <= '0;
              word_cnt_q <= '0;
            end
          end
        end
        StScan: begin
          word_cnt_q <= word_cnt_q + 1'b1;
          if (issue_last) begin
            qword_q <= '0;
            t_q     <= t_q + 1'b1;
          end else begin
            qword_q <= qword_q + 6'd1;
          end
          drain_q <= '0;
        end
        StDrain: begin
          drain_q <= drain_q + 3'd1;
          lane_q  <= '0;
          rank_q  <= '0;
        end
        StEmit: begin
          if (emit_fire) begin
            if (rank_q == k_q - 3'd1) begin
              rank_q <= '0;
              if (lane_q == batch_q - LaneW'(1)) begin
                q_done_q <= q_done_q + 32'(batch_q);
                lane_q   <= '0;
                qword_q  <= '0;
                batch_q  <= (remaining - 32'(batch_q) > 32'(Lanes)) ? LaneW'(Lanes)
                                                                   : LaneW'(remaining - 32'(batch_q));
              end else begin
                lane_q <= lane_q + LaneW'(1);
              end
            end else begin
              rank_q <= rank_q + 3'd1;
            end
          end
        end
        StDone: begin
          cycles_q <= cycle_cnt_q;
        end
        default: ;
      endcase
    end
  end

  assign busy_o   = (state_q != StIdle);
  assign done_o   = (state_q == StDone) && !out_valid_q;
  assign status_o = status_q;
  assign cycles_o = cycles_q;

  logic unused;
  assign unused = ^{in_tlast_seen_q, emit_done, dims_i[31:9], k_i[31:3], flags_i[31:1],
                    mem_waddr64[IdxW+5:MemAw+2]};

endmodule
