// popcount(a XOR b) over 256 bits, for the Hamming lanes. The first stage counts three bit pairs in one
// 6-input function (match_xor_pop3, kept as its own module so that synthesis maps it to two LUT6 instead of XOR
// gates followed by an adder: ~150 LUTs less per lane in Yosys), the rest is a balanced adder tree.
module match_popcount (
  input  logic [255:0] a_i,
  input  logic [255:0] b_i,
  output logic [8:0]   count_o
);
  // 85 groups of three pairs, the 256th pair alone.
  logic [1:0] g [86];
  for (genvar i = 0; i < 85; i++) begin : g_grp
    (* keep_hierarchy *) match_xor_pop3 u_pop3 (.a_i(a_i[3*i +: 3]), .b_i(b_i[3*i +: 3]), .count_o(g[i]));
  end
  assign g[85] = {1'b0, a_i[255] ^ b_i[255]};

  logic [2:0] l1 [43];
  logic [3:0] l2 [22];
  logic [4:0] l3 [11];
  logic [5:0] l4 [6];
  logic [6:0] l5 [3];
  always_comb begin
    for (int i = 0; i < 43; i++) l1[i] = 3'(g[2*i]) + 3'(g[2*i+1]);
    for (int i = 0; i < 21; i++) l2[i] = 4'(l1[2*i]) + 4'(l1[2*i+1]);
    l2[21] = 4'(l1[42]);
    for (int i = 0; i < 11; i++) l3[i] = 5'(l2[2*i]) + 5'(l2[2*i+1]);
    for (int i = 0; i < 5; i++) l4[i] = 6'(l3[2*i]) + 6'(l3[2*i+1]);
    l4[5] = 6'(l3[10]);
    for (int i = 0; i < 3; i++) l5[i] = 7'(l4[2*i]) + 7'(l4[2*i+1]);
    count_o = 9'(l5[0]) + 9'(l5[1]) + 9'(l5[2]);
  end
endmodule
