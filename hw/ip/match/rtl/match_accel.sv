// match_accel: exact k-NN descriptor matcher IP (the fabric side of covis::Matcher).
//
// Control: AXI4-Lite (ap_ctrl_hs block and arguments, generated from data/match.regs.json).
// Data: one 64-bit AXI4-Stream in (`src`: train rows then query rows, 8 bytes per beat) and one 64-bit
// AXI4-Stream out (`knn`: k beats per query, {distance, train index}, TUSER on rank 0, TLAST on the run's last
// beat). ap_done rises only after the last result beat has been accepted. Port names follow a Vitis HLS export
// of hls/match/match_accel.cc so that one driver serves both.
module match_accel #(
  parameter int unsigned LANES       = match_reg_pkg::LanesDefault,       // Hamming lanes
  parameter int unsigned TRAIN_WORDS = match_reg_pkg::TrainWordsDefault,
  parameter int unsigned L2_LANES    = match_reg_pkg::L2LanesDefault      // squared-L2 lanes (even, <= LANES)
) (
  input  logic        ap_clk,
  input  logic        ap_rst_n,

  input  logic        s_axi_control_AWVALID,
  output logic        s_axi_control_AWREADY,
  input  logic [match_reg_pkg::AddressBits-1:0] s_axi_control_AWADDR,
  input  logic        s_axi_control_WVALID,
  output logic        s_axi_control_WREADY,
  input  logic [31:0] s_axi_control_WDATA,
  input  logic [3:0]  s_axi_control_WSTRB,
  output logic        s_axi_control_BVALID,
  input  logic        s_axi_control_BREADY,
  output logic [1:0]  s_axi_control_BRESP,
  input  logic        s_axi_control_ARVALID,
  output logic        s_axi_control_ARREADY,
  input  logic [match_reg_pkg::AddressBits-1:0] s_axi_control_ARADDR,
  output logic        s_axi_control_RVALID,
  input  logic        s_axi_control_RREADY,
  output logic [31:0] s_axi_control_RDATA,
  output logic [1:0]  s_axi_control_RRESP,
  output logic        interrupt,

  input  logic [63:0] src_TDATA,
  input  logic        src_TVALID,
  output logic        src_TREADY,
  input  logic        src_TLAST,
  input  logic [0:0]  src_TUSER,

  output logic [63:0] knn_TDATA,
  output logic        knn_TVALID,
  input  logic        knn_TREADY,
  output logic        knn_TLAST,
  output logic [0:0]  knn_TUSER
);

  logic        ap_start, ap_done, ap_idle;
  logic [31:0] n_train, n_query, k, metric, dims, train_base, flags, status, cycles;
  logic        busy;
  // One active-high synchronous reset for the register block and the core (Vitis HLS cores reset synchronously on
  // ap_rst_n as well). An asynchronous active-low reset made Yosys place one inverter per flip-flop (~600 LUTs).
  logic        rst;
  assign rst = !ap_rst_n;

  match_reg_top #(
    .LANES      (LANES),
    .TRAIN_WORDS(TRAIN_WORDS),
    .L2_LANES   (L2_LANES)
  ) u_reg (
    .clk_i           (ap_clk),
    .rst_i           (rst),
    .s_axi_awvalid_i (s_axi_control_AWVALID),
    .s_axi_awready_o (s_axi_control_AWREADY),
    .s_axi_awaddr_i  (s_axi_control_AWADDR),
    .s_axi_wvalid_i  (s_axi_control_WVALID),
    .s_axi_wready_o  (s_axi_control_WREADY),
    .s_axi_wdata_i   (s_axi_control_WDATA),
    .s_axi_wstrb_i   (s_axi_control_WSTRB),
    .s_axi_bvalid_o  (s_axi_control_BVALID),
    .s_axi_bready_i  (s_axi_control_BREADY),
    .s_axi_bresp_o   (s_axi_control_BRESP),
    .s_axi_arvalid_i (s_axi_control_ARVALID),
    .s_axi_arready_o (s_axi_control_ARREADY),
    .s_axi_araddr_i  (s_axi_control_ARADDR),
    .s_axi_rvalid_o  (s_axi_control_RVALID),
    .s_axi_rready_i  (s_axi_control_RREADY),
    .s_axi_rdata_o   (s_axi_control_RDATA),
    .s_axi_rresp_o   (s_axi_control_RRESP),
    .ap_start_o      (ap_start),
    .ap_done_i       (ap_done),
    .ap_idle_i       (ap_idle),
    .ap_ready_i      (ap_done),  // not pipelined: ready for the next start exactly when done
    .interrupt_o     (interrupt),
    .n_train_o       (n_train),
    .n_query_o       (n_query),
    .k_o             (k),
    .metric_o        (metric),
    .dims_o          (dims),
    .train_base_o    (train_base),
    .flags_o         (flags),
    .status_i        (status),
    .status_vld_i    (ap_done),
    .cycles_i        (cycles),
    .cycles_vld_i    (ap_done)
  );

  match_core #(
    .HamLanes  (LANES),
    .L2Lanes   (L2_LANES),
    .TrainWords(TRAIN_WORDS)
  ) u_core (
    .clk_i        (ap_clk),
    .rst_i        (rst),
    .start_i      (ap_start),
    .busy_o       (busy),
    .done_o       (ap_done),
    .n_train_i    (n_train),
    .n_query_i    (n_query),
    .k_i          (k),
    .metric_i     (metric),
    .dims_i       (dims),
    .train_base_i (train_base),
    .flags_i      (flags),
    .status_o     (status),
    .cycles_o     (cycles),
    .in_tdata_i   (src_TDATA),
    .in_tvalid_i  (src_TVALID),
    .in_tready_o  (src_TREADY),
    .in_tlast_i   (src_TLAST),
    .out_tdata_o  (knn_TDATA),
    .out_tvalid_o (knn_TVALID),
    .out_tready_i (knn_TREADY),
    .out_tlast_o  (knn_TLAST),
    .out_tuser_o  (knn_TUSER)
  );

  assign ap_idle = !busy;

  logic unused_tuser;
  assign unused_tuser = src_TUSER[0];

endmodule
