// Exact k-NN core of match_accel. The train set is loaded into on-chip memory from the input stream; then the
// queries are taken in batches (HamLanes queries for Hamming, L2Lanes for squared L2, one per lane) and every train
// word is broadcast past all lanes, each keeping its own sorted k-best list. Three processes overlap:
//   loader   train rows into the train memory (|t|^2 of each row into the norm memory), then the next batch's
//            queries into the lanes' shadow buffers (|q|^2 beside them) while the current batch is scanned;
//   scanner  one train word per clock to the lanes; after a batch, copies the k-best lists to the result registers
//            and swaps the query buffers;
//   emitter  streams the previous batch's results while the scanner works on the next one.
// See docs/kernels/match.md for the stream format and the cycle model.
module match_core #(
  parameter int unsigned HamLanes   = match_reg_pkg::LanesDefault,
  parameter int unsigned L2Lanes    = match_reg_pkg::L2LanesDefault,    // even, <= HamLanes (lanes l < L2Lanes share the k-best list)
  parameter int unsigned TrainWords = match_reg_pkg::TrainWordsDefault  // 256-bit words of train memory (= Hamming descriptors)
) (
  input  logic        clk_i,
  input  logic        rst_i,         // synchronous, active high (as the register block's)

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

  // Input stream: train rows (unless flags.keep_train), then query rows; 64-bit little-endian bytes, rows padded
  // to whole 256-bit words (4 beats per 32 bytes).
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

  localparam int unsigned MemAw   = $clog2(TrainWords);
  localparam int unsigned IdxW    = MemAw;                 // train row within the tile
  localparam int unsigned CntW    = MemAw + 1;             // counts up to TrainWords
  localparam int unsigned HamDistW = 9;
  localparam int unsigned L2DistW = 25;   // < 352 * 255^2 < 2^25 - 1, so all ones stays the sentinel
  localparam int unsigned LaneW   = $clog2(HamLanes + 1);  // counts up to HamLanes
  localparam int unsigned LaneSelW = (HamLanes > 1) ? $clog2(HamLanes) : 1;
  localparam int unsigned L2SelW   = (L2Lanes > 1) ? $clog2(L2Lanes) : 1;
  localparam int unsigned MaxL2Dims = match_reg_pkg::MaxL2Dims;  // dims_q (9 bits) and rw_q (1..11 words) hold it
  localparam int unsigned MaxK     = match_reg_pkg::MaxK;          // slots of every k-best list
  localparam int unsigned KW       = $clog2(MaxK + 1);             // k and the rank counter, 0..MaxK
  localparam int unsigned RankSelW = (MaxK > 1) ? $clog2(MaxK) : 1;  // a slot of a list
  localparam int unsigned Pipe    = 6;   // clocks from the last read issue to a settled k-best list (L2: 5 + 1)

  // Status bits (match.regs.json STATUS).
  localparam int unsigned ErrNTrain   = match_reg_pkg::StatusBadNTrainLsb;
  localparam int unsigned ErrNQuery   = match_reg_pkg::StatusBadNQueryLsb;
  localparam int unsigned ErrK        = match_reg_pkg::StatusBadKLsb;
  localparam int unsigned ErrMetric   = match_reg_pkg::StatusBadMetricLsb;
  localparam int unsigned ErrDims     = match_reg_pkg::StatusBadDimsLsb;
  localparam int unsigned ErrTooLarge = match_reg_pkg::StatusTrainTooLargeLsb;
  localparam int unsigned ErrNoTrain  = match_reg_pkg::StatusNoTrainLsb;
  localparam int unsigned ErrFraming  = match_reg_pkg::StatusFramingLsb;
  localparam logic [31:0] MetricL2    = 32'(match_reg_pkg::MetricSquaredL2);
  localparam logic [31:0] MetricHam   = 32'(match_reg_pkg::MetricHamming);

  typedef enum logic [1:0] {StIdle, StCheck, StRun, StDone} state_e;
  typedef enum logic [1:0] {LdIdle, LdTrain, LdQuery, LdFull} ld_state_e;
  typedef enum logic [2:0] {ScIdle, ScWaitQ, ScScan, ScDrain, ScCapture, ScEnd} sc_state_e;

  state_e    state_q, state_d;
  ld_state_e ld_state_q;
  sc_state_e sc_state_q;

  // Run parameters, captured at start.
  logic [31:0] n_train_q, n_query_q, base_q;
  logic [KW-1:0] k_q;
  logic        l2_q;
  logic [3:0]  rw_q;          // 256-bit words per row: Hamming 1, L2 ceil(dims / 32) (1..11)
  logic        keep_q;
  logic [31:0] status_q;
  logic [31:0] cycles_q, cycle_cnt_q;
  logic [8:0]  dims_q;
  logic [LaneW-1:0] bsize_q;  // queries per batch in this metric
  // What the train memory holds (for keep_train).
  logic        have_train_q;
  logic        train_l2_q;
  logic [8:0]  train_dims_q;
  logic [31:0] train_n_q;

  // ----------------------------------------------------------------------------------------------------------
  // Parameter check.
  logic [3:0]  rw_d;
  logic [31:0] err_d;
  logic [35:0] train_words_needed;
  always_comb begin
    rw_d = (metric_i == MetricL2) ? 4'((dims_i[8:0] + 9'd31) >> 5) : 4'd1;
    err_d = '0;
    if (n_query_i == 32'd0) err_d[ErrNQuery] = 1'b1;
    if (k_i == 32'd0 || k_i > 32'(MaxK)) err_d[ErrK] = 1'b1;
    if (metric_i > MetricL2) err_d[ErrMetric] = 1'b1;  // the metrics are 0 and 1
    if (dims_i == 32'd0 || (metric_i == MetricHam && dims_i > 32'(match_reg_pkg::MaxHammingBytes)) ||
        (metric_i != MetricHam && dims_i > 32'(MaxL2Dims))) err_d[ErrDims] = 1'b1;
    if (flags_i[0]) begin
      if (!have_train_q || train_l2_q != (metric_i == MetricL2) || 32'(train_dims_q) != dims_i) begin
        err_d[ErrNoTrain] = 1'b1;
      end
    end else if (n_train_i == 32'd0) begin
      err_d[ErrNTrain] = 1'b1;
    end
  end
  assign train_words_needed = 36'(n_train_q) * 36'(rw_q);

  // ----------------------------------------------------------------------------------------------------------
  // Train memory: four 64-bit banks (a load writes one beat per clock, a scan reads one 256-bit word), and the
  // norm memory with |t|^2 of every row (squared L2 only).
  logic             mem_we;
  logic [MemAw+1:0] mem_waddr64;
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

  // Per row: {sum of its bytes (17 bits), |t|^2 (25 bits)}.
  logic             norm_we;
  logic [IdxW-1:0]  norm_waddr;
  logic [41:0]      norm_wdata;
  logic [IdxW-1:0]  norm_raddr;
  logic [41:0]      norm_rdata_q;
  logic [41:0]      norm_mem [TrainWords];
  always_ff @(posedge clk_i) begin
    if (norm_we) norm_mem[norm_waddr] <= norm_wdata;
    if (mem_re) norm_rdata_q <= norm_mem[norm_raddr];
  end

  // ----------------------------------------------------------------------------------------------------------
  // Loader.
  logic             in_fire;
  logic [CntW+3:0]  ld_beat_q;      // train: beats loaded; query: beat within the query (0 .. 4*rw-1)
  logic [LaneW-1:0] ld_lane_q;      // query: lane being written
  logic [LaneW-1:0] ld_nb_q;        // query: size of the batch being loaded
  logic [31:0]      ld_q_done_q;    // queries whose load finished before this batch
  logic [IdxW-1:0]  ld_row_q;       // train: row being loaded
  logic [5:0]       ld_rbeat_q;     // train: beat within the row
  logic             buf_q;          // L2 query stores: active buffer (the loader fills !buf_q)
  logic             shadow_full_q;  // a loaded batch waits in the shadow buffers
  logic [LaneW-1:0] shadow_nb_q;
  logic             swap;           // scanner takes the shadow batch

  logic [5:0]       row_beats;
  logic             ld_row_last, ld_query_last, ld_batch_last, ld_train_last;
  logic [31:0]      ld_remaining;
  assign row_beats     = {rw_q, 2'b00};
  assign ld_train_last = 36'(ld_beat_q) == {train_words_needed[33:0], 2'b00} - 36'd1;
  assign ld_row_last   = (ld_state_q == LdTrain) ? (ld_rbeat_q == row_beats - 6'd1)
                                                 : (ld_beat_q[5:0] == row_beats - 6'd1);
  assign ld_query_last = (ld_state_q == LdQuery) && ld_row_last;
  assign ld_batch_last = ld_query_last && (ld_lane_q == ld_nb_q - LaneW'(1));
  assign ld_remaining  = n_query_q - ld_q_done_q;

  assign in_tready_o = (ld_state_q == LdTrain) || (ld_state_q == LdQuery);
  assign in_fire     = in_tready_o && in_tvalid_i;
  assign mem_we      = (ld_state_q == LdTrain) && in_tvalid_i;
  assign mem_waddr64 = (MemAw+2)'(ld_beat_q);

  // Norm unit: sum of squared bytes of every loaded row, beat by beat (3 clocks of latency). Train rows go to the
  // norm memory, queries to their lane's shadow |q|^2.
  logic             nu_valid_q [3];
  logic             nu_first_q [3];
  logic             nu_last_q  [3];
  logic             nu_train_q [3];
  logic             nu_bend_q  [3];   // last beat of a query batch
  logic [IdxW-1:0]  nu_row_q   [3];
  logic [LaneW-1:0] nu_lane_q  [3];
  logic [63:0]      nu_word_q;
  logic [15:0]      nu_sq_q [8];
  logic [18:0]      nu_sum_q;
  logic [24:0]      nu_acc_q, nu_row;
  logic [10:0]      nu_bsum_q;      // sum of the beat's bytes (two clocks late, with nu_sum_q)
  logic [10:0]      nu_bsum1_q;
  logic [16:0]      nu_bacc_q, nu_brow;

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      for (int i = 0; i < 3; i++) begin
        nu_valid_q[i] <= 1'b0;
        nu_first_q[i] <= 1'b0;
        nu_last_q[i]  <= 1'b0;
        nu_train_q[i] <= 1'b0;
        nu_bend_q[i]  <= 1'b0;
        nu_row_q[i]   <= '0;
        nu_lane_q[i]  <= '0;
      end
    end else begin
      nu_valid_q[0] <= in_fire;
      nu_first_q[0] <= (ld_state_q == LdTrain) ? (ld_rbeat_q == 6'd0) : (ld_beat_q[5:0] == 6'd0);
      nu_last_q[0]  <= ld_row_last;
      nu_train_q[0] <= ld_state_q == LdTrain;
      nu_bend_q[0]  <= in_fire && ld_batch_last;
      nu_row_q[0]   <= ld_row_q;
      nu_lane_q[0]  <= ld_lane_q;
      for (int i = 1; i < 3; i++) begin
        nu_valid_q[i] <= nu_valid_q[i-1];
        nu_first_q[i] <= nu_first_q[i-1];
        nu_last_q[i]  <= nu_last_q[i-1];
        nu_train_q[i] <= nu_train_q[i-1];
        nu_bend_q[i]  <= nu_bend_q[i-1];
        nu_row_q[i]   <= nu_row_q[i-1];
        nu_lane_q[i]  <= nu_lane_q[i-1];
      end
    end
  end
  always_ff @(posedge clk_i) begin
    nu_word_q <= in_tdata_i;
    for (int i = 0; i < 8; i++) nu_sq_q[i] <= 16'(nu_word_q[8*i +: 8]) * 16'(nu_word_q[8*i +: 8]);
    nu_sum_q <= ((19'(nu_sq_q[0]) + 19'(nu_sq_q[1])) + (19'(nu_sq_q[2]) + 19'(nu_sq_q[3]))) +
                ((19'(nu_sq_q[4]) + 19'(nu_sq_q[5])) + (19'(nu_sq_q[6]) + 19'(nu_sq_q[7])));
    nu_bsum1_q <= ((11'(nu_word_q[7:0]) + 11'(nu_word_q[15:8])) + (11'(nu_word_q[23:16]) + 11'(nu_word_q[31:24]))) +
                  ((11'(nu_word_q[39:32]) + 11'(nu_word_q[47:40])) + (11'(nu_word_q[55:48]) + 11'(nu_word_q[63:56])));
    nu_bsum_q <= nu_bsum1_q;
    if (nu_valid_q[2]) begin
      nu_acc_q  <= nu_row;
      nu_bacc_q <= nu_brow;
    end
  end
  assign nu_row     = (nu_first_q[2] ? 25'd0 : nu_acc_q) + 25'(nu_sum_q);
  assign nu_brow    = (nu_first_q[2] ? 17'd0 : nu_bacc_q) + 17'(nu_bsum_q);
  assign norm_we    = nu_valid_q[2] && nu_last_q[2] && nu_train_q[2];
  assign norm_waddr = nu_row_q[2];
  assign norm_wdata = {nu_brow, nu_row};

  // ----------------------------------------------------------------------------------------------------------
  // Scanner.
  logic [MemAw-1:0] sc_addr_q;     // train word being issued (rows are contiguous, rw words each)
  logic [3:0]       sc_word_q;     // word within the row
  logic [CntW-1:0]  sc_row_q;      // row being issued
  logic [LaneW-1:0] sc_nb_q;       // queries in the batch being scanned
  logic [31:0]      sc_q_done_q;   // queries of finished batches
  logic [2:0]       sc_drain_q;
  logic             issue, issue_first, issue_last, scan_last, kb_init, cap;
  logic [31:0]      n_rows;

  assign n_rows      = n_train_q;
  assign issue       = (sc_state_q == ScScan);
  assign issue_first = (sc_word_q == 4'd0);
  assign issue_last  = (sc_word_q == rw_q - 4'd1);
  assign scan_last   = issue && issue_last && (32'(sc_row_q) == n_rows - 32'd1);
  assign mem_re      = issue;
  assign mem_raddr   = sc_addr_q;
  assign norm_raddr  = sc_row_q[IdxW-1:0];
  assign swap        = (sc_state_q == ScWaitQ) && shadow_full_q;
  assign kb_init     = swap;

  // Sideband: stage i+1 of the scan pipeline (1 = memory output).
  logic             s_valid_q [5];
  logic             s_first_q [5];
  logic             s_last_q  [5];
  logic [IdxW-1:0]  s_idx_q   [5];
  logic [24:0]      s_tn_q    [2:3];   // |t|^2 from the norm memory (valid with stage 2 onwards)
  logic [16:0]      s_st_q    [2:3];   // sum of the row's bytes
  logic signed [26:0] s_tna_q, s_tnb_q; // stage 4: |t|^2 for plain lanes, |t|^2 - 256 sum(t) for centred ones
  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      for (int i = 0; i < 5; i++) begin
        s_valid_q[i] <= 1'b0;
        s_first_q[i] <= 1'b0;
        s_last_q[i]  <= 1'b0;
        s_idx_q[i]   <= '0;
      end
    end else begin
      s_valid_q[0] <= issue;
      s_first_q[0] <= issue_first;
      s_last_q[0]  <= issue_last;
      s_idx_q[0]   <= sc_row_q[IdxW-1:0];
      for (int i = 1; i < 5; i++) begin
        s_valid_q[i] <= s_valid_q[i-1];
        s_first_q[i] <= s_first_q[i-1];
        s_last_q[i]  <= s_last_q[i-1];
        s_idx_q[i]   <= s_idx_q[i-1];
      end
    end
  end
  always_ff @(posedge clk_i) begin
    s_tn_q[2] <= norm_rdata_q[24:0];
    s_st_q[2] <= norm_rdata_q[41:25];
    s_tn_q[3] <= s_tn_q[2];
    s_st_q[3] <= s_st_q[2];
    s_tna_q   <= 27'(s_tn_q[3]);
    s_tnb_q   <= 27'(s_tn_q[3]) - 27'({s_st_q[3], 8'd0});
  end

  // ----------------------------------------------------------------------------------------------------------
  // Hamming lanes (all HamLanes) and L2 lanes (the first L2Lanes), with their k-best lists.
  logic [8:0]            ham_dist [HamLanes];
  logic [255:0]          l2_qword [L2Lanes];
  logic [16*18-1:0]      l2_psum  [L2Lanes];
  logic [24:0]           l2_cdist [L2Lanes];
  logic [MaxK*L2DistW-1:0]  res_wide [L2Lanes];   // L2 distances of the shared lists
  logic [MaxK*HamDistW-1:0] res_dist [HamLanes];  // low 9 bits: the Hamming distance (all ones = none)
  logic [MaxK*IdxW-1:0]     res_idx  [HamLanes];
  logic [255:0]          t_word;
  assign t_word = mem_rdata;

  for (genvar l = 0; l < HamLanes; l++) begin : g_ham
    match_ham_lane u_lane (
      .clk_i,
      .q_we_i    (in_fire && ld_state_q == LdQuery && !l2_q && ld_lane_q == LaneW'(l)),
      .q_word_i  (ld_beat_q[1:0]),
      .q_wdata_i (in_tdata_i),
      .swap_i    (swap),
      .t_row_i   (t_word),
      .idle_i    (l2_q),
      .dist_o    (ham_dist[l])
    );
  end

  // Two L2 lanes share one DSP48 per byte, and two DSPs cascade: with A = (qb - 128) * 2^17 + qa (signed, fits the
  // 25-bit port) and B = t, P = A0 * t0 + A1 * t1 = lo + hi * 2^17 with lo = qa0*t0 + qa1*t1 in [0, 2^17) and
  // hi = (qb0 - 128)*t0 + (qb1 - 128)*t1 signed, so both lanes' two-product sums come out of one DSP pair with no
  // fabric adder. The odd lane's store already holds q - 128 (bit 7 flipped on write).
  for (genvar p = 0; p < (L2Lanes + 1) / 2; p++) begin : g_pair
    for (genvar j = 0; j < 16; j++) begin : g_bytes
      logic signed [24:0] a0, a1;
      logic signed [35:0] p_q;
      if (2*p + 1 < L2Lanes) begin : g_two
        assign a0 = {l2_qword[2*p+1][16*j +: 8], 9'd0, l2_qword[2*p][16*j +: 8]};
        assign a1 = {l2_qword[2*p+1][16*j+8 +: 8], 9'd0, l2_qword[2*p][16*j+8 +: 8]};
      end else begin : g_one
        assign a0 = 25'({1'b0, l2_qword[2*p][16*j +: 8]});
        assign a1 = 25'({1'b0, l2_qword[2*p][16*j+8 +: 8]});
      end
      always_ff @(posedge clk_i) begin
        p_q <= 36'(a0 * $signed({1'b0, t_word[16*j +: 8]})) + 36'(a1 * $signed({1'b0, t_word[16*j+8 +: 8]}));
      end
      assign l2_psum[2*p][18*j +: 18] = {1'b0, p_q[16:0]};
      if (2*p + 1 < L2Lanes) begin : g_hi
        assign l2_psum[2*p+1][18*j +: 18] = p_q[34:17];
        logic unused_p;
        assign unused_p = p_q[35];
      end else begin : g_lo
        logic unused_p;
        assign unused_p = ^p_q[35:17];  // a single lane: the upper field is zero
      end
    end
  end

  for (genvar l = 0; l < L2Lanes; l++) begin : g_l2
    match_l2_lane #(.Centred(l % 2 == 1)) u_lane (
      .clk_i,
      .q_we_i       (in_fire && ld_state_q == LdQuery && l2_q && ld_lane_q == LaneW'(l)),
      .q_addr_i     ({!buf_q, ld_beat_q[5:2]}),
      .q_bank_i     (ld_beat_q[1:0]),
      .q_wdata_i    ((l % 2 == 1) ? (in_tdata_i ^ {8{8'h80}}) : in_tdata_i),
      .qn_we_i      (nu_valid_q[2] && nu_last_q[2] && !nu_train_q[2] && nu_lane_q[2] == LaneW'(l)),
      .qn_i         (nu_row),
      .swap_i       (swap),
      .q_raddr_i    ({buf_q, sc_word_q}),
      .q_word_o     (l2_qword[l]),
      .psum_i       (l2_psum[l]),
      .c_valid_i    (s_valid_q[3]),
      .c_first_i    (s_first_q[3]),
      .c_last_i     (s_last_q[3]),
      .c_tn_i       ((l % 2 == 1) ? s_tnb_q : s_tna_q),
      .idle_i       (!l2_q),
      .cand_dist_o  (l2_cdist[l])
    );
  end

  // The candidate of a shared list: the run's metric picks the pipeline stage (Hamming 2, L2 5); the lane whose
  // metric is not running holds its candidate at 0, so an OR merges the two without a per-lane multiplexer.
  logic            kb_valid_l2, kb_valid_ham;
  logic [IdxW-1:0] kb_idx_l2, kb_idx_ham;
  assign kb_valid_ham = s_valid_q[1] && !l2_q;
  assign kb_valid_l2  = s_valid_q[4] && s_last_q[4] && l2_q;
  assign kb_idx_ham   = s_idx_q[1];
  assign kb_idx_l2    = s_idx_q[4];

  for (genvar l = 0; l < HamLanes; l++) begin : g_kb
    if (l < L2Lanes) begin : g_wide
      logic [MaxK*L2DistW-1:0] wide;
      match_kbest #(.DistW(L2DistW), .IdxW(IdxW)) u_kbest (
        .clk_i,
        .init_i     (kb_init),
        .c_valid_i  (kb_valid_l2 || kb_valid_ham),
        .c_dist_i   (l2_cdist[l] | L2DistW'(ham_dist[l])),
        .c_idx_i    (l2_q ? kb_idx_l2 : kb_idx_ham),
        .cap_i      (cap),
        .res_dist_o (wide),
        .res_idx_o  (res_idx[l])
      );
      assign res_wide[l] = wide;
      // In a Hamming run the distance is <= 256 and the sentinel is all ones: the low 9 bits say both.
      for (genvar j = 0; j < MaxK; j++) begin : g_low
        assign res_dist[l][HamDistW*j +: HamDistW] = wide[L2DistW*j +: HamDistW];
      end
    end else begin : g_narrow
      match_kbest #(.DistW(HamDistW), .IdxW(IdxW)) u_kbest (
        .clk_i,
        .init_i     (kb_init),
        .c_valid_i  (kb_valid_ham),
        .c_dist_i   (ham_dist[l]),
        .c_idx_i    (kb_idx_ham),
        .cap_i      (cap),
        .res_dist_o (res_dist[l]),
        .res_idx_o  (res_idx[l])
      );
    end
  end

  // ----------------------------------------------------------------------------------------------------------
  // Emitter: the result registers of the batch captured last, k beats per query, while the next batch scans.
  logic             em_busy_q, em_final_q;
  logic [LaneW-1:0] em_nb_q, em_lane_q;
  logic [KW-1:0]    em_rank_q;
  logic             out_valid_q, out_last_q, out_first_q;
  logic [63:0]      out_data_q;
  logic             emit_fire, emit_batch_last;
  // Two multiplexers: index and 9-bit distance over all lanes (Hamming), the full distance over the shared lists
  // only (L2), instead of one 26-bit one over all lanes.
  logic [MaxK*HamDistW-1:0] emit_lane_ham;
  logic [MaxK*L2DistW-1:0]  emit_lane_wide;
  logic [MaxK*IdxW-1:0]     emit_lane_idx;
  logic [HamDistW-1:0]   emit_ham;
  logic [L2DistW-1:0]    emit_wide;
  logic [IdxW-1:0]       emit_idx;
  logic                  emit_none;
  logic [L2DistW-1:0]    emit_dist;

  assign emit_lane_ham  = res_dist[em_lane_q[LaneSelW-1:0]];
  assign emit_lane_idx  = res_idx[em_lane_q[LaneSelW-1:0]];
  assign emit_lane_wide = res_wide[em_lane_q[L2SelW-1:0]];
  assign emit_ham       = emit_lane_ham[HamDistW*em_rank_q[RankSelW-1:0] +: HamDistW];
  assign emit_wide      = emit_lane_wide[L2DistW*em_rank_q[RankSelW-1:0] +: L2DistW];
  assign emit_idx       = emit_lane_idx[IdxW*em_rank_q[RankSelW-1:0] +: IdxW];
  assign emit_dist      = l2_q ? emit_wide : L2DistW'(emit_ham);
  assign emit_none      = l2_q ? (emit_wide == '1) : (emit_ham == '1);
  assign emit_fire       = em_busy_q && (!out_valid_q || out_tready_i);
  assign emit_batch_last = (em_rank_q == k_q - KW'(1)) && (em_lane_q == em_nb_q - LaneW'(1));
  assign cap             = (sc_state_q == ScCapture) && !em_busy_q;

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      out_valid_q <= 1'b0;
      out_last_q  <= 1'b0;
      out_first_q <= 1'b0;
      out_data_q  <= '0;
    end else if (emit_fire) begin
      out_valid_q <= 1'b1;
      out_last_q  <= emit_batch_last && em_final_q;
      out_first_q <= em_rank_q == '0;
      if (emit_none) out_data_q <= {2{32'(match_reg_pkg::NoNeighbourBeat)}};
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
  // Top-level control.
  logic run_end;
  assign run_end = (sc_state_q == ScEnd) && !em_busy_q && !out_valid_q;

  always_comb begin
    state_d = state_q;
    unique case (state_q)
      StIdle:  if (start_i) state_d = StCheck;
      StCheck: state_d = (status_q[6:0] != '0 || (!keep_q && train_words_needed > 36'(TrainWords))) ? StDone
                                                                                                   : StRun;
      StRun:   if (run_end) state_d = StDone;
      StDone:  state_d = StIdle;
      default: state_d = StIdle;
    endcase
  end

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      state_q       <= StIdle;
      ld_state_q    <= LdIdle;
      sc_state_q    <= ScIdle;
      n_train_q     <= '0;
      n_query_q     <= '0;
      base_q        <= '0;
      k_q           <= KW'(1);
      l2_q          <= 1'b0;
      rw_q          <= 4'd1;
      dims_q        <= '0;
      keep_q        <= 1'b0;
      bsize_q       <= '0;
      status_q      <= '0;
      cycles_q      <= '0;
      cycle_cnt_q   <= '0;
      have_train_q  <= 1'b0;
      train_l2_q    <= 1'b0;
      train_dims_q  <= '0;
      train_n_q     <= '0;
      ld_beat_q     <= '0;
      ld_lane_q     <= '0;
      ld_nb_q       <= '0;
      ld_q_done_q   <= '0;
      ld_row_q      <= '0;
      ld_rbeat_q    <= '0;
      buf_q         <= 1'b0;
      shadow_full_q <= 1'b0;
      shadow_nb_q   <= '0;
      sc_addr_q     <= '0;
      sc_word_q     <= '0;
      sc_row_q      <= '0;
      sc_nb_q       <= '0;
      sc_q_done_q   <= '0;
      sc_drain_q    <= '0;
      em_busy_q     <= 1'b0;
      em_final_q    <= 1'b0;
      em_nb_q       <= '0;
      em_lane_q     <= '0;
      em_rank_q     <= '0;
    end else begin
      state_q <= state_d;
      if (state_q != StIdle) cycle_cnt_q <= cycle_cnt_q + 32'd1;

      // ---- top
      unique case (state_q)
        StIdle: begin
          if (start_i) begin
            n_train_q   <= n_train_i;
            n_query_q   <= n_query_i;
            base_q      <= train_base_i;
            k_q         <= k_i[KW-1:0];
            l2_q        <= metric_i == MetricL2;
            rw_q        <= rw_d;
            dims_q      <= dims_i[8:0];
            keep_q      <= flags_i[0];
            bsize_q     <= (metric_i == MetricL2) ? LaneW'(L2Lanes) : LaneW'(HamLanes);
            status_q    <= err_d;
            cycle_cnt_q <= 32'd1;
          end
        end
        StCheck: begin
          ld_beat_q     <= '0;
          ld_lane_q     <= '0;
          ld_q_done_q   <= '0;
          ld_row_q      <= '0;
          ld_rbeat_q    <= '0;
          ld_nb_q       <= (n_query_q > 32'(bsize_q)) ? bsize_q : LaneW'(n_query_q);
          shadow_full_q <= 1'b0;
          sc_q_done_q   <= '0;
          if (keep_q) begin
            n_train_q <= train_n_q;
          end else if (status_q[6:0] == '0 && train_words_needed > 36'(TrainWords)) begin
            status_q[ErrTooLarge] <= 1'b1;
          end
          if (state_d == StDone) cycles_q <= cycle_cnt_q + 32'd1;
          if (state_d == StRun) begin
            ld_state_q <= keep_q ? LdQuery : LdTrain;
            sc_state_q <= ScWaitQ;
            if (!keep_q) have_train_q <= 1'b0;  // the old train image is overwritten from here on
          end
        end
        StRun: begin
          // Latched one clock before the done pulse, when the register block samples it.
          if (run_end) cycles_q <= cycle_cnt_q + 32'd1;
        end
        StDone: begin
          ld_state_q <= LdIdle;
          sc_state_q <= ScIdle;
        end
        default: ;
      endcase

      // ---- loader
      unique case (ld_state_q)
        LdTrain: begin
          if (in_fire) begin
            ld_beat_q <= ld_beat_q + 1'b1;
            if (in_tlast_i) status_q[ErrFraming] <= 1'b1;  // TLAST belongs to the last query beat
            if (ld_row_last) begin
              ld_rbeat_q <= '0;
              ld_row_q   <= ld_row_q + 1'b1;
            end else begin
              ld_rbeat_q <= ld_rbeat_q + 6'd1;
            end
            if (ld_train_last) begin
              have_train_q <= 1'b1;
              train_l2_q   <= l2_q;
              train_dims_q <= dims_q;
              train_n_q    <= n_train_q;
              ld_state_q   <= LdQuery;
              ld_beat_q    <= '0;
            end
          end
        end
        LdQuery: begin
          if (in_fire) begin
            if (in_tlast_i != (ld_batch_last && ld_remaining == 32'(ld_nb_q))) status_q[ErrFraming] <= 1'b1;
            if (ld_row_last) begin
              ld_beat_q <= '0;
              ld_lane_q <= ld_lane_q + LaneW'(1);
            end else begin
              ld_beat_q <= ld_beat_q + 1'b1;
            end
            if (ld_batch_last) ld_state_q <= LdFull;
          end
        end
        LdFull: begin
          // Wait for the norm unit to deliver |q|^2 of the last query, then for the scanner to take the batch.
          if (nu_bend_q[2]) begin
            shadow_full_q <= 1'b1;
            shadow_nb_q   <= ld_nb_q;
          end
          if (swap) begin
            ld_q_done_q <= ld_q_done_q + 32'(ld_nb_q);
            ld_lane_q   <= '0;
            ld_beat_q   <= '0;
            ld_nb_q     <= (ld_remaining - 32'(ld_nb_q) > 32'(bsize_q)) ? bsize_q
                                                                          : LaneW'(ld_remaining - 32'(ld_nb_q));
            ld_state_q  <= (ld_remaining == 32'(ld_nb_q)) ? LdIdle : LdQuery;
          end
        end
        default: ;
      endcase
      if (swap) shadow_full_q <= 1'b0;

      // ---- scanner
      unique case (sc_state_q)
        ScWaitQ: begin
          if (swap) begin
            buf_q      <= !buf_q;
            sc_nb_q    <= shadow_nb_q;
            sc_addr_q  <= '0;
            sc_word_q  <= '0;
            sc_row_q   <= '0;
            sc_state_q <= ScScan;
          end
        end
        ScScan: begin
          sc_addr_q <= sc_addr_q + 1'b1;
          if (issue_last) begin
            sc_word_q <= '0;
            sc_row_q  <= sc_row_q + 1'b1;
          end else begin
            sc_word_q <= sc_word_q + 4'd1;
          end
          sc_drain_q <= '0;
          if (scan_last) sc_state_q <= ScDrain;
        end
        ScDrain: begin
          sc_drain_q <= sc_drain_q + 3'd1;
          if (sc_drain_q == 3'(Pipe - 1)) sc_state_q <= ScCapture;
        end
        ScCapture: begin
          if (cap) begin
            sc_q_done_q <= sc_q_done_q + 32'(sc_nb_q);
            sc_state_q  <= (sc_q_done_q + 32'(sc_nb_q) == n_query_q) ? ScEnd : ScWaitQ;
          end
        end
        default: ;
      endcase

      // ---- emitter
      if (cap) begin
        em_busy_q  <= 1'b1;
        em_nb_q    <= sc_nb_q;
        em_final_q <= sc_q_done_q + 32'(sc_nb_q) == n_query_q;
        em_lane_q  <= '0;
        em_rank_q  <= '0;
      end else if (emit_fire) begin
        if (em_rank_q == k_q - KW'(1)) begin
          em_rank_q <= '0;
          em_lane_q <= em_lane_q + LaneW'(1);
          if (em_lane_q == em_nb_q - LaneW'(1)) em_busy_q <= 1'b0;
        end else begin
          em_rank_q <= em_rank_q + KW'(1);
        end
      end
    end
  end

  assign busy_o   = (state_q != StIdle);
  assign done_o   = (state_q == StDone);
  assign status_o = status_q;
  assign cycles_o = cycles_q;

  logic unused;
  assign unused = ^{dims_i[31:9], k_i[31:KW], flags_i[31:1], ld_beat_q[CntW+3:MemAw+2],  
                    sc_row_q[CntW-1]};

endmodule
