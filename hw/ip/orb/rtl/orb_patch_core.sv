// orb_patch_core: run control of orb_patch_accel (docs/kernels/orb.md, "Hardware"; registers in
// docs/kernels/orb_patch.md). Checks the arguments, then runs three decoupled parts:
//   orb_patch_fetch  keypoint list + patch rows over AR/R into two buffer slots (and the moments, mode 1),
//   orb_harris / orb_brief  compute on the filled slot (mode 0 / mode 1), reading the two buffer copies,
//   orb_patch_writer  one record per keypoint over AW/W/B, in list order.
// A keypoint whose patch leaves the level gets an all-zero record (and the bad_keypoint status bit). The run ends
// when every record is written and acknowledged; CYCLES counts from start to done.
`include "prim_axi_ports.svh"

module orb_patch_core (
  `PRIM_AP_CTRL_PORTS,  // clock, synchronous reset, ap_ctrl_hs handshake
  // arguments (register block) and results (valid with done_o)
  input  logic [31:0] mode_i,
  input  logic [31:0] level_addr_i,
  input  logic [31:0] level_stride_i,
  input  logic [31:0] blur_addr_i,
  input  logic [31:0] blur_stride_i,
  input  logic [31:0] width_i,
  input  logic [31:0] height_i,
  input  logic [31:0] kp_addr_i,
  input  logic [31:0] kp_count_i,
  input  logic [31:0] out_addr_i,
  output logic [31:0] status_o,
  output logic [31:0] cycles_o,
  // AXI4 master (64-bit, one ID)
  `PRIM_AXI_M_PORTS
);

  localparam logic [31:0] StatusBadSize     = orb_patch_reg_pkg::StatusBadSize;
  localparam logic [31:0] StatusBadKeypoint = orb_patch_reg_pkg::StatusBadKeypoint;
  localparam logic [31:0] StatusAxiError    = orb_patch_reg_pkg::StatusAxiError;
  localparam logic [31:0] StatusBadAlign    = orb_patch_reg_pkg::StatusBadAlign;
  localparam logic [31:0] StatusBadMode     = orb_patch_reg_pkg::StatusBadMode;
  localparam logic [31:0] MaxSize           = 32'(orb_patch_reg_pkg::MaxSize);

  typedef enum logic [2:0] {CIdle, CCheck, CRun, CDrain, CDone} state_e;
  typedef enum logic [1:0] {KWait, KEngine, KHold} kstate_e;
  state_e  state_q;
  kstate_e kstate_q;

  logic [31:0] mode_q, level_addr_q, level_stride_q, blur_addr_q, blur_stride_q, width_q, height_q;
  logic [31:0] kp_addr_q, kp_count_q, out_addr_q;
  logic [31:0] status_q, cycles_q, written_q;
  logic        cslot_q;   // slot the compute side takes next
  logic        bad_rec_q; // the record being held is a zero record

  // ---------------------------------------------------------------- argument check
  logic        describe;
  logic [31:0] arg_err;
  assign describe = mode_q == 32'(orb_patch_reg_pkg::ModeDescribe);
  always_comb begin
    arg_err = '0;
    if (mode_q > 32'(orb_patch_reg_pkg::ModeDescribe)) begin  // the modes are 0 and 1
      arg_err |= StatusBadMode;
    end else begin
      if (width_q == 32'd0 || width_q > MaxSize || height_q == 32'd0 || height_q > MaxSize ||
          level_stride_q < width_q || (describe && blur_stride_q < width_q)) arg_err |= StatusBadSize;
      if (level_addr_q[2:0] != 3'd0 || level_stride_q[2:0] != 3'd0 || kp_addr_q[2:0] != 3'd0 ||
          out_addr_q[2:0] != 3'd0 || (describe && (blur_addr_q[2:0] != 3'd0 || blur_stride_q[2:0] != 3'd0)))
        arg_err |= StatusBadAlign;
    end
  end

  logic run_start;
  assign run_start = state_q == CCheck && arg_err == '0 && kp_count_q != 32'd0;

  // ---------------------------------------------------------------- fetch
  logic [1:0]       slot_full, slot_bad;
  logic [5:0]       slot_off;            // slot s at [3s +: 3]
  logic [63:0]      slot_m10, slot_m01;  // slot s at [32s +: 32]
  logic             release_slot;
  logic             bad_keypoint, rd_error;
  logic             buf_we;
  logic [8:0]       buf_waddr;
  logic [63:0]      buf_wdata;

  orb_patch_fetch u_fetch (
    .clk_i          (clk_i),
    .rst_i          (rst_i),
    .start_i        (run_start),
    .mode_i         (describe),
    .level_addr_i   (level_addr_q),
    .level_stride_i (level_stride_q),
    .blur_addr_i    (blur_addr_q),
    .blur_stride_i  (blur_stride_q),
    .width_i        (width_q[11:0]),
    .height_i       (height_q[11:0]),
    .kp_addr_i      (kp_addr_q),
    .kp_count_i     (kp_count_q),
    .m_araddr_o     (m_araddr_o),
    .m_arlen_o      (m_arlen_o),
    .m_arvalid_o    (m_arvalid_o),
    .m_arready_i    (m_arready_i),
    .m_rdata_i      (m_rdata_i),
    .m_rresp_i      (m_rresp_i),
    .m_rlast_i      (m_rlast_i),
    .m_rvalid_i     (m_rvalid_i),
    .m_rready_o     (m_rready_o),
    .buf_we_o       (buf_we),
    .buf_waddr_o    (buf_waddr),
    .buf_wdata_o    (buf_wdata),
    .slot_full_o    (slot_full),
    .slot_bad_o     (slot_bad),
    .slot_off_o     (slot_off),
    .slot_m10_o     (slot_m10),
    .slot_m01_o     (slot_m01),
    .release_i      (release_slot),
    .release_slot_i (cslot_q),
    .bad_keypoint_o (bad_keypoint),
    .rd_error_o     (rd_error)
  );

  // ---------------------------------------------------------------- patch buffer (two copies)
  logic        re_a, re_b;
  logic [8:0]  raddr_a, raddr_b;
  logic [63:0] rdata_a, rdata_b;

  orb_patch_buf u_buf_a (
    .clk_i (clk_i), .we_i (buf_we), .waddr_i (buf_waddr), .wdata_i (buf_wdata),
    .re_i (re_a), .raddr_i (raddr_a), .rdata_o (rdata_a)
  );
  orb_patch_buf u_buf_b (
    .clk_i (clk_i), .we_i (buf_we), .waddr_i (buf_waddr), .wdata_i (buf_wdata),
    .re_i (re_b), .raddr_i (raddr_b), .rdata_o (rdata_b)
  );

  // ---------------------------------------------------------------- engines
  logic engine_start;
  assign engine_start = state_q == CRun && kstate_q == KWait && slot_full[cslot_q] && !slot_bad[cslot_q];

  logic        h_busy, h_re, h_done;
  logic [8:0]  h_raddr_a, h_raddr_b;
  logic [63:0] h_score;
  orb_harris u_harris (
    .clk_i     (clk_i),
    .rst_i     (rst_i),
    .start_i   (engine_start && !describe),
    .slot_i    (cslot_q),
    .off_i     (cslot_q ? slot_off[5:3] : slot_off[2:0]),
    .busy_o    (h_busy),
    .re_o      (h_re),
    .raddr_a_o (h_raddr_a),
    .raddr_b_o (h_raddr_b),
    .rdata_a_i (rdata_a),
    .rdata_b_i (rdata_b),
    .done_o    (h_done),
    .score_o   (h_score)
  );

  logic         d_busy, d_re, d_done;
  logic [8:0]   d_raddr_a, d_raddr_b;
  logic [31:0]  d_m10, d_m01;
  logic [5:0]   d_bin;
  logic [255:0] d_desc;
  orb_brief u_brief (
    .clk_i     (clk_i),
    .rst_i     (rst_i),
    .start_i   (engine_start && describe),
    .slot_i    (cslot_q),
    .off_i     (cslot_q ? slot_off[5:3] : slot_off[2:0]),
    .m10_i     (cslot_q ? slot_m10[63:32] : slot_m10[31:0]),
    .m01_i     (cslot_q ? slot_m01[63:32] : slot_m01[31:0]),
    .busy_o    (d_busy),
    .re_o      (d_re),
    .raddr_a_o (d_raddr_a),
    .raddr_b_o (d_raddr_b),
    .rdata_a_i (rdata_a),
    .rdata_b_i (rdata_b),
    .done_o    (d_done),
    .m10_o     (d_m10),
    .m01_o     (d_m01),
    .bin_o     (d_bin),
    .desc_o    (d_desc)
  );

  assign re_a = describe ? d_re : h_re;
  assign re_b = re_a;
  assign raddr_a = describe ? d_raddr_a : h_raddr_a;
  assign raddr_b = describe ? d_raddr_b : h_raddr_b;

  // ---------------------------------------------------------------- records
  logic            rec_valid, rec_ready, writer_idle, wr_error;
  logic [383:0]    rec_data;   // beat i at [64i +: 64]
  always_comb begin
    rec_data = '0;
    if (!bad_rec_q) begin
      if (describe) rec_data = {d_desc, 58'd0, d_bin, d_m01, d_m10};
      else rec_data[63:0] = h_score;
    end
  end
  assign rec_valid = state_q == CRun && kstate_q == KHold;

  orb_patch_writer u_writer (
    .clk_i       (clk_i),
    .rst_i       (rst_i),
    .start_i     (run_start),
    .base_i      (out_addr_q),
    .rec_valid_i (rec_valid),
    .rec_ready_o (rec_ready),
    .rec_beats_i (describe ? 3'(orb_patch_reg_pkg::DescribeRecordBytes / 8) : 3'(orb_patch_reg_pkg::HarrisRecordBytes / 8)),
    .rec_data_i  (rec_data),
    .m_awaddr_o  (m_awaddr_o),
    .m_awlen_o   (m_awlen_o),
    .m_awvalid_o (m_awvalid_o),
    .m_awready_i (m_awready_i),
    .m_wdata_o   (m_wdata_o),
    .m_wstrb_o   (m_wstrb_o),
    .m_wlast_o   (m_wlast_o),
    .m_wvalid_o  (m_wvalid_o),
    .m_wready_i  (m_wready_i),
    .m_bresp_i   (m_bresp_i),
    .m_bvalid_i  (m_bvalid_i),
    .m_bready_o  (m_bready_o),
    .idle_o      (writer_idle),
    .error_o     (wr_error)
  );

  // The slot is free once the engine has read it (or at once for a zero record).
  assign release_slot = state_q == CRun && ((kstate_q == KEngine && (h_done || d_done)) ||
                                            (kstate_q == KWait && slot_full[cslot_q] && slot_bad[cslot_q]));

  // ---------------------------------------------------------------- control
  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      state_q <= CIdle;
      kstate_q <= KWait;
      mode_q <= '0;
      level_addr_q <= '0;
      level_stride_q <= '0;
      blur_addr_q <= '0;
      blur_stride_q <= '0;
      width_q <= '0;
      height_q <= '0;
      kp_addr_q <= '0;
      kp_count_q <= '0;
      out_addr_q <= '0;
      status_q <= '0;
      cycles_q <= '0;
      written_q <= '0;
      cslot_q <= 1'b0;
      bad_rec_q <= 1'b0;
    end else begin
      if (state_q != CIdle) cycles_q <= cycles_q + 32'd1;
      unique case (state_q)
        CIdle: begin
          if (start_i) begin
            mode_q <= mode_i;
            level_addr_q <= level_addr_i;
            level_stride_q <= level_stride_i;
            blur_addr_q <= blur_addr_i;
            blur_stride_q <= blur_stride_i;
            width_q <= width_i;
            height_q <= height_i;
            kp_addr_q <= kp_addr_i;
            kp_count_q <= kp_count_i;
            out_addr_q <= out_addr_i;
            cycles_q <= 32'd1;
            state_q <= CCheck;
          end
        end
        CCheck: begin
          status_q <= arg_err;
          written_q <= '0;
          cslot_q <= 1'b0;
          kstate_q <= KWait;
          bad_rec_q <= 1'b0;
          state_q <= run_start ? CRun : CDone;
        end
        CRun: begin
          unique case (kstate_q)
            KWait: begin
              if (slot_full[cslot_q]) begin
                bad_rec_q <= slot_bad[cslot_q];
                kstate_q <= slot_bad[cslot_q] ? KHold : KEngine;
              end
            end
            KEngine: begin
              if (h_done || d_done) kstate_q <= KHold;
            end
            KHold: begin
              if (rec_ready) begin
                cslot_q <= !cslot_q;
                written_q <= written_q + 32'd1;
                kstate_q <= KWait;
                if (written_q + 32'd1 == kp_count_q) state_q <= CDrain;
              end
            end
            default: kstate_q <= KWait;
          endcase
        end
        CDrain: begin
          if (writer_idle) begin
            status_q <= status_q | (bad_keypoint ? StatusBadKeypoint : 32'd0) |
                        ((rd_error || wr_error) ? StatusAxiError : 32'd0);
            state_q <= CDone;
          end
        end
        CDone: begin
          state_q <= CIdle;
        end
        default: state_q <= CIdle;
      endcase
    end
  end

  assign done_o = state_q == CDone;
  assign ready_o = done_o;
  assign idle_o = state_q == CIdle;
  assign status_o = status_q;
  assign cycles_o = cycles_q;

  // Busy flags are for waveform debugging only.
  logic unused_busy;
  assign unused_busy = ^{h_busy, d_busy};

endmodule
