// Number of differing bit pairs among three: the first stage of match_popcount, one 6-input function.
module match_xor_pop3 (
  input  logic [2:0] a_i,
  input  logic [2:0] b_i,
  output logic [1:0] count_o
);
  assign count_o = {1'b0, a_i[0] ^ b_i[0]} + {1'b0, a_i[1] ^ b_i[1]} + {1'b0, a_i[2] ^ b_i[2]};
endmodule
