// The one AXI4 write channel of orb_level, shared by its three output streams (corners, blurred level, next
// level): round-robin over the writers with a complete burst buffered; AW, then the W beats of that burst, then
// the next grant. B responses are always accepted and counted; any error response is remembered.
module orb_axi_write_mux #(
  parameter int unsigned N = 3
) (
  input  logic        clk_i,
  input  logic        rst_i,
  input  logic        clear_i,      // start of a run: forget the error
  input  logic [N-1:0]      req_i,
  input  logic [N*32-1:0]   req_addr_i,
  input  logic [N*4-1:0]    req_len_i,
  output logic [N-1:0]      grant_o,
  output logic [N-1:0]      pop_o,
  input  logic [N*72-1:0]   head_i,
  output logic        idle_o,       // nothing granted, no response outstanding
  output logic        err_o,
  // AXI4 write address / data / response
  output logic [31:0] awaddr_o,
  output logic [7:0]  awlen_o,
  output logic        awvalid_o,
  input  logic        awready_i,
  output logic [63:0] wdata_o,
  output logic [7:0]  wstrb_o,
  output logic        wlast_o,
  output logic        wvalid_o,
  input  logic        wready_i,
  input  logic [1:0]  bresp_i,
  input  logic        bvalid_i,
  output logic        bready_o
);

  localparam int unsigned SW = N > 1 ? $clog2(N) : 1;

  typedef enum logic [1:0] {StIdle, StAw, StW} state_e;
  state_e state_q;
  logic [SW-1:0] sel_q, last_q;
  logic [31:0]   awaddr_q;
  logic [3:0]    len_q, beat_q;
  logic [7:0]    outstanding_q;
  logic          err_q;

  // Round-robin pick: the requester after last_q in circular order, without a modulo (a divider in synthesis): walk k = N .. 1 so
  // that the nearest one after last_q is assigned last.
  logic          pick_valid;
  logic [SW-1:0] pick;
  logic [SW:0]   cand;
  always_comb begin
    pick_valid = 1'b0;
    pick = '0;
    cand = '0;
    for (int k = N; k >= 1; k--) begin
      cand = {1'b0, last_q} + (SW+1)'(k);
      if (cand >= (SW+1)'(N)) cand = cand - (SW+1)'(N);
      if (req_i[SW'(cand)]) begin
        pick_valid = 1'b1;
        pick = SW'(cand);
      end
    end
  end

  logic aw_fire, w_fire, b_fire;
  assign aw_fire = state_q == StAw && awready_i;
  assign w_fire  = state_q == StW && wready_i;
  assign b_fire  = bvalid_i;

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      state_q       <= StIdle;
      sel_q         <= '0;
      last_q        <= SW'(N - 1);
      awaddr_q      <= '0;
      len_q         <= '0;
      beat_q        <= '0;
      outstanding_q <= '0;
      err_q         <= 1'b0;
    end else begin
      unique case (state_q)
        StIdle: begin
          if (pick_valid) begin
            sel_q    <= pick;
            last_q   <= pick;
            awaddr_q <= req_addr_i[32*pick +: 32];
            len_q    <= req_len_i[4*pick +: 4];
            beat_q   <= '0;
            state_q  <= StAw;
          end
        end
        StAw: if (awready_i) state_q <= StW;
        StW: begin
          if (wready_i) begin
            beat_q <= beat_q + 4'd1;
            if (beat_q == len_q) state_q <= StIdle;
          end
        end
        default: state_q <= StIdle;
      endcase
      outstanding_q <= outstanding_q + (aw_fire ? 8'd1 : 8'd0) - (b_fire ? 8'd1 : 8'd0);
      if (clear_i) err_q <= 1'b0;
      else if (b_fire && bresp_i != 2'b00) err_q <= 1'b1;
    end
  end

  always_comb begin
    grant_o = '0;
    pop_o   = '0;
    if (state_q == StIdle && pick_valid) grant_o[pick] = 1'b1;
    if (w_fire) pop_o[sel_q] = 1'b1;
  end

  // The selected writer's head through an unpacked array, not a variable part-select of head_i: Verilator 5.006
  // copied the 216-bit bus into 7 words and, for sel_q = 2, read an 8th before masking (UBSan, pl_orb_twin_test).
  logic [71:0] heads [N];
  for (genvar i = 0; i < N; i++) begin : g_heads
    assign heads[i] = head_i[72*i +: 72];
  end
  logic [71:0] head;
  assign head      = heads[sel_q];
  assign awaddr_o  = awaddr_q;
  assign awlen_o   = {4'b0, len_q};
  assign awvalid_o = state_q == StAw;
  assign wdata_o   = head[63:0];
  assign wstrb_o   = head[71:64];
  assign wlast_o   = beat_q == len_q;
  assign wvalid_o  = state_q == StW;
  assign bready_o  = 1'b1;
  assign idle_o    = state_q == StIdle && outstanding_q == '0 && !pick_valid;
  assign err_o     = err_q;

endmodule
