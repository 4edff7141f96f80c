// axi_hp_pick (part of axi_hp_arbiter): round-robin choice among requesters (or, with FixedPriority, the lowest
// requesting index), held from the cycle it is first shown until accept_i.
module axi_hp_pick #(
  parameter int unsigned N = 2,
  parameter bit          FixedPriority = 1'b0,
  localparam int unsigned SW = N > 1 ? $clog2(N) : 1
) (
  input  logic          clk_i,
  input  logic          rst_ni,
  input  logic [N-1:0]  req_i,
  input  logic          accept_i,
  output logic [SW-1:0] sel_o,
  output logic          valid_o
);
  logic          held_q;
  logic [SW-1:0] held_sel_q, last_q;
  // The requester after last_q in circular order, without a modulo (a divider in synthesis): walk k = N .. 1 so
  // that the nearest one after last_q is assigned last.
  logic          pick_valid;
  logic [SW-1:0] pick;
  logic [SW:0]   cand;
  always_comb begin
    pick_valid = 1'b0;
    pick = '0;
    cand = '0;
    for (int k = N; k >= 1; k--) begin
      // Fixed priority walks N-1 .. 0 so that the lowest requester is assigned last.
      if (FixedPriority) begin
        cand = (SW+1)'(k - 1);
      end else begin
        cand = {1'b0, last_q} + (SW+1)'(k);
        if (cand >= (SW+1)'(N)) cand = cand - (SW+1)'(N);
      end
      if (req_i[SW'(cand)]) begin
        pick_valid = 1'b1;
        pick = SW'(cand);
      end
    end
  end

  // A held request is shown regardless of req_i: the master keeps VALID up until the handshake anyway.
  assign sel_o   = held_q ? held_sel_q : pick;
  assign valid_o = held_q || pick_valid;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      held_q     <= 1'b0;
      held_sel_q <= '0;
      last_q     <= SW'(N - 1);
    end else begin
      if (valid_o && accept_i) begin
        held_q <= 1'b0;
        last_q <= sel_o;
      end else if (valid_o) begin
        held_q     <= 1'b1;
        held_sel_q <= sel_o;
      end
    end
  end
endmodule
