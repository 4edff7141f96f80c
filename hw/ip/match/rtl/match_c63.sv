// Counter stage of match_popcount, kept as its own module so that synthesis maps it to one 6-input LUT per
// output bit instead of dissolving the tree into adders and carry chains (~50 % more LUTs in Yosys 0.23).
// Ones among six bits of one weight: 3 LUT6. Written as a table so that it stays three 6-input functions.
(* keep_hierarchy *)
module match_c63 (
  input  logic [5:0] x_i,
  output logic [2:0] count_o
);
  logic [2:0] counts [64];
  for (genvar v = 0; v < 64; v++) begin : g_count
    assign counts[v] = 3'($countones(6'(v)));
  end
  assign count_o = counts[x_i];
endmodule
