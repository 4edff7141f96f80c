// orb_brief: angle bin and steered BRIEF descriptor of one keypoint (docs/kernels/orb.md sections 4 and 7).
//
// Angle: the 64-bin integer quantiser, compare-only: fold (|m10|, |m01|) into the first octant, count the in-octant
// bin boundaries below the angle with |m01'| * 2^43 > |m10'| * kOrbTanQ43[i] on one 21x43-bit multiplier (8 cycles),
// unfold by the swap and the signs. Bit-exact with covis::QuantizeOrbAngle.
//
// Descriptor: one test per clock through a 5-stage pipeline: the rotated-test ROM (first quadrant, orb_brief_rom)
// gives both sample offsets, the quadrant of the bin turns them by quarter turns (exact), the two offsets address
// the two copies of the patch buffer (37x37 blurred patch, row r at words {slot, 6r ..}, column c at byte off + c),
// and bit = B(p1) < B(p2) shifts into the descriptor. 256 tests + ~14 cycles of angle and pipeline per keypoint,
// below the ~300 memory beats the fetch needs for the next keypoint's patches, so the fetch bounds the rate.
module orb_brief (
  input  logic         clk_i,
  input  logic         rst_i,
  input  logic         start_i,
  input  logic         slot_i,
  input  logic [2:0]   off_i,    // (x - 18) & 7
  input  logic [31:0]  m10_i,
  input  logic [31:0]  m01_i,
  output logic         busy_o,
  // buffer read ports (copy A: first sample point, copy B: second)
  output logic         re_o,
  output logic [8:0]   raddr_a_o,
  output logic [8:0]   raddr_b_o,
  input  logic [63:0]  rdata_a_i,
  input  logic [63:0]  rdata_b_i,
  // result, held until the next start
  output logic         done_o,
  output logic [31:0]  m10_o,
  output logic [31:0]  m01_o,
  output logic [5:0]   bin_o,
  output logic [255:0] desc_o
);

  typedef enum logic [2:0] {BIdle, BAbs, BAngle, BBin, BTests} state_e;
  state_e state_q;

  // round(tan(2.8125 + 5.625 i degrees) * 2^43), the in-octant bin boundaries (kOrbTanQ43).
  function automatic logic [42:0] tan_q43(input logic [2:0] i);
    unique case (i)
      3'd0: tan_q43 = 43'd432124340460;
      3'd1: tan_q43 = 43'd1304777144928;
      3'd2: tan_q43 = 43'd2203306602693;
      3'd3: tan_q43 = 43'd3147292408561;
      3'd4: tan_q43 = 43'd4160242164968;
      3'd5: tan_q43 = 43'd5272175264032;
      3'd6: tan_q43 = 43'd6523627194980;
      default: tan_q43 = 43'd7972314009107;
    endcase
  endfunction

  logic        slot_q;
  logic [2:0]  off_q;
  logic [31:0] m10_q, m01_q;
  logic [20:0] ax_q, ay_q;
  logic        swapped_q, neg10_q, neg01_q;
  logic [3:0]  ang_i_q;
  logic [63:0] prod_q;
  logic [3:0]  t_q;
  logic [5:0]  bin_q;

  // ---------------- angle
  logic [31:0] abs10, abs01;
  logic [20:0] ax, ay;
  assign abs10 = m10_q[31] ? -m10_q : m10_q;
  assign abs01 = m01_q[31] ? -m01_q : m01_q;
  assign ax = abs10[20:0];
  assign ay = abs01[20:0];
  // |m| < 2^20 by construction (orb_moments); the upper bits are always zero.
  logic unused_abs;
  assign unused_abs = ^{abs10[31:21], abs01[31:21]};

  logic above;
  assign above = {ay_q, 43'd0} > prod_q;

  logic [5:0] bin_fold, bin_half, bin;
  always_comb begin
    bin_fold = swapped_q ? 6'd16 - 6'(t_q) : 6'(t_q);
    bin_half = neg10_q ? 6'd32 - bin_fold : bin_fold;
    bin = neg01_q ? 6'd0 - bin_half : bin_half;  // (64 - b) mod 64
  end

  // ---------------- tests
  logic [8:0]  issue_q;            // next test to issue, 256 = all issued
  logic [8:0]  got_q;              // descriptor bits collected
  logic        rom_en;
  logic [23:0] rom_data;
  assign rom_en = state_q == BTests && !issue_q[8];

  orb_brief_rom u_rom (
    .clk_i  (clk_i),
    .en_i   (rom_en),
    .addr_i ({bin_q[3:0], issue_q[7:0]}),
    .data_o (rom_data)
  );

  // Quarter turns of the bin's quadrant: (dx, dy) -> (-dy, dx), q times.
  function automatic logic [11:0] turn(input logic [11:0] p, input logic [1:0] q);
    logic [5:0] dx, dy;
    dx = p[5:0];
    dy = p[11:6];
    unique case (q)
      2'd0: turn = {dy, dx};
      2'd1: turn = {dx, 6'd0 - dy};
      2'd2: turn = {6'd0 - dy, 6'd0 - dx};
      default: turn = {6'd0 - dx, dy};
    endcase
  endfunction

  // Buffer address and lane of a sample offset {dy, dx} (each -18..18).
  function automatic logic [11:0] locate(input logic [11:0] p, input logic [2:0] off, input logic slot);
    logic [5:0] row, col, byte_pos;
    logic [7:0] word;
    row = p[11:6] + 6'd18;
    col = p[5:0] + 6'd18;
    byte_pos = col + {3'b000, off};
    word = {row, 2'b00} + {1'b0, row, 1'b0} + {5'd0, byte_pos[5:3]};
    locate = {slot, word, byte_pos[2:0]};
  endfunction

  logic        s1_valid_q, s2_valid_q, s3_valid_q;
  logic [8:0]  s2_addr_a_q, s2_addr_b_q;
  logic [2:0]  s2_lane_a_q, s2_lane_b_q, s3_lane_a_q, s3_lane_b_q;
  logic [255:0] desc_q;
  logic        done_q;

  logic [11:0] loc_a, loc_b;
  assign loc_a = locate(turn(rom_data[11:0], bin_q[5:4]), off_q, slot_q);
  assign loc_b = locate(turn(rom_data[23:12], bin_q[5:4]), off_q, slot_q);

  assign re_o = s2_valid_q;
  assign raddr_a_o = s2_addr_a_q;
  assign raddr_b_o = s2_addr_b_q;

  logic [7:0] pix_a, pix_b;
  assign pix_a = rdata_a_i[{s3_lane_a_q, 3'b000} +: 8];
  assign pix_b = rdata_b_i[{s3_lane_b_q, 3'b000} +: 8];

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      state_q <= BIdle;
      slot_q <= 1'b0;
      off_q <= '0;
      m10_q <= '0;
      m01_q <= '0;
      ax_q <= '0;
      ay_q <= '0;
      swapped_q <= 1'b0;
      neg10_q <= 1'b0;
      neg01_q <= 1'b0;
      ang_i_q <= '0;
      prod_q <= '0;
      t_q <= '0;
      bin_q <= '0;
      issue_q <= '0;
      got_q <= '0;
      s1_valid_q <= 1'b0;
      s2_valid_q <= 1'b0;
      s3_valid_q <= 1'b0;
      s2_addr_a_q <= '0;
      s2_addr_b_q <= '0;
      s2_lane_a_q <= '0;
      s2_lane_b_q <= '0;
      s3_lane_a_q <= '0;
      s3_lane_b_q <= '0;
      desc_q <= '0;
      done_q <= 1'b0;
    end else begin
      done_q <= 1'b0;
      // Test pipeline: ROM -> addresses -> buffer read -> compare.
      s1_valid_q <= rom_en;
      s2_valid_q <= s1_valid_q;
      s3_valid_q <= s2_valid_q;
      if (s1_valid_q) begin
        s2_addr_a_q <= loc_a[11:3];
        s2_addr_b_q <= loc_b[11:3];
        s2_lane_a_q <= loc_a[2:0];
        s2_lane_b_q <= loc_b[2:0];
      end
      s3_lane_a_q <= s2_lane_a_q;
      s3_lane_b_q <= s2_lane_b_q;
      if (s3_valid_q) desc_q <= {pix_a < pix_b, desc_q[255:1]};

      unique case (state_q)
        BIdle: begin
          if (start_i) begin
            state_q <= BAbs;
            slot_q <= slot_i;
            off_q <= off_i;
            m10_q <= m10_i;
            m01_q <= m01_i;
          end
        end
        BAbs: begin
          swapped_q <= ay > ax;
          ax_q <= (ay > ax) ? ay : ax;
          ay_q <= (ay > ax) ? ax : ay;
          neg10_q <= m10_q[31];
          neg01_q <= m01_q[31];
          ang_i_q <= '0;
          t_q <= '0;
          state_q <= BAngle;
        end
        BAngle: begin
          if (ang_i_q <= 4'd7) prod_q <= 64'(ax_q) * 64'(tan_q43(ang_i_q[2:0]));
          if (ang_i_q >= 4'd1) t_q <= t_q + {3'b000, above};
          ang_i_q <= ang_i_q + 4'd1;
          if (ang_i_q == 4'd8) state_q <= BBin;
        end
        BBin: begin
          bin_q <= bin;
          issue_q <= '0;
          got_q <= '0;
          state_q <= BTests;
        end
        BTests: begin
          if (!issue_q[8]) issue_q <= issue_q + 9'd1;
          if (s3_valid_q) begin
            got_q <= got_q + 9'd1;
            if (got_q == 9'd255) begin
              done_q <= 1'b1;
              state_q <= BIdle;
            end
          end
        end
        default: state_q <= BIdle;
      endcase
    end
  end

  assign busy_o = state_q != BIdle;
  assign done_o = done_q;
  assign m10_o = m10_q;
  assign m01_o = m01_q;
  assign bin_o = bin_q;
  assign desc_o = desc_q;

endmodule
