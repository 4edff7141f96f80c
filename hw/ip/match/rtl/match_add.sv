// Two-input signed adder with one bit of growth, kept as its own module so that synthesis maps every node of the
// matcher's adder trees to one carry chain (one LUT per bit). Written inline, Yosys 0.23 merges a tree into a
// multi-operand $macc and builds it from LUT full adders instead (~50 % more LUTs for the L2 lane's tree).
(* keep_hierarchy *)
module match_add #(
  parameter int unsigned W = 8   // operand width; the sum has W + 1 bits
) (
  input  logic signed [W-1:0] a_i,
  input  logic signed [W-1:0] b_i,
  output logic signed [W:0]   sum_o
);
  assign sum_o = (W+1)'(a_i) + (W+1)'(b_i);
endmodule
