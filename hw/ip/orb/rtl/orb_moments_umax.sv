// orb_moments_umax: umax[|v|], the half-width of cv::ORB's radius-15 moment disc at row offset |v| (0..15). The
// moments mask (orb_moments) and the fetch's row span (orb_patch_fetch) must agree on it, so it lives here once.
module orb_moments_umax (
  input  logic [3:0] av_i,
  output logic [3:0] umax_o
);
  always_comb begin
    unique case (av_i)
      4'd0, 4'd1, 4'd2, 4'd3: umax_o = 4'd15;
      4'd4, 4'd5, 4'd6:       umax_o = 4'd14;
      4'd7, 4'd8:             umax_o = 4'd13;
      4'd9:                   umax_o = 4'd12;
      4'd10:                  umax_o = 4'd11;
      4'd11:                  umax_o = 4'd10;
      4'd12:                  umax_o = 4'd9;
      4'd13:                  umax_o = 4'd8;
      4'd14:                  umax_o = 4'd6;
      default:                umax_o = 4'd3;
    endcase
  end
endmodule
