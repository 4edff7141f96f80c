// First stage of match_popcount, kept as its own module so that synthesis maps it to one 6-input LUT per
// output bit (see match_popcount.sv).
// Differing bit pairs among three: 2 LUT6.
(* keep_hierarchy *)
module match_pop3 (
  input  logic [2:0] a_i,
  input  logic [2:0] b_i,
  output logic [1:0] count_o
);
  assign count_o = {1'b0, a_i[0] ^ b_i[0]} + {1'b0, a_i[1] ^ b_i[1]} + {1'b0, a_i[2] ^ b_i[2]};
endmodule
