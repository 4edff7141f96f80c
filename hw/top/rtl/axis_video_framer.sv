// Puts AXI4-Stream video framing on a plain DMA stream: TUSER on the first beat of a frame, TLAST on the last
// beat of every line. A simple-mode AXI DMA emits TLAST only at the end of a transfer (= end of the frame); the
// FAST IP wants the video convention, so this sits between MM2S and the IP. The line length is a register
// (LINE_BEATS; 0 passes TLAST through). A new frame starts after every input TLAST, so the framer needs no
// frame-size register and resynchronises after each transfer.
//
// Registers (AXI4-Lite, 32-bit): 0x00 ID = 0x5646524D ("VFRM"), 0x04 VERSION = 0x00010000, 0x08 LINE_BEATS (RW,
// 12 bits used). Any other offset answers SLVERR.
`include "prim_axi_ports.svh"

module axis_video_framer #(
  parameter int unsigned DataWidth = 8
) (
  input  logic clk_i,
  input  logic rst_ni,

  `PRIM_AXIL_S_PORTS,

  input  logic [DataWidth-1:0] in_tdata_i,
  input  logic                 in_tvalid_i,
  output logic                 in_tready_o,
  input  logic                 in_tlast_i,

  output logic [DataWidth-1:0] out_tdata_o,
  output logic                 out_tvalid_o,
  input  logic                 out_tready_i,
  output logic                 out_tuser_o,
  output logic                 out_tlast_o
);
  localparam logic [31:0] IdValue = 32'h5646_524D;
  localparam logic [31:0] VersionValue = 32'h0001_0000;
  localparam logic [1:0] RespOkay = 2'b00;
  localparam logic [1:0] RespSlvErr = 2'b10;

  logic [11:0] line_beats_q;
  logic [11:0] count_q;
  logic        sof_q;
  logic        b_pending_q, r_pending_q;
  logic [1:0]  b_resp_q, r_resp_q;
  logic [31:0] r_data_q;

  logic wr_en;
  assign wr_en = s_awvalid_i && s_wvalid_i && !b_pending_q;
  assign s_awready_o = wr_en;
  assign s_wready_o = wr_en;
  assign s_bvalid_o = b_pending_q;
  assign s_bresp_o = b_resp_q;
  assign s_arready_o = s_arvalid_i && !r_pending_q;
  assign s_rvalid_o = r_pending_q;
  assign s_rdata_o = r_data_q;
  assign s_rresp_o = r_resp_q;

  logic [31:0] rd_mux;
  logic        rd_hit;
  always_comb begin
    rd_hit = 1'b1;
    unique case (s_araddr_i[7:0])
      8'h00: rd_mux = IdValue;
      8'h04: rd_mux = VersionValue;
      8'h08: rd_mux = {20'd0, line_beats_q};
      default: begin
        rd_mux = '0;
        rd_hit = 1'b0;
      end
    endcase
  end

  // Stream path: combinational pass-through, framing from the counters.
  logic line_end;
  assign line_end = line_beats_q != '0 ? count_q == line_beats_q - 12'd1 : in_tlast_i;
  assign out_tdata_o = in_tdata_i;
  assign out_tvalid_o = in_tvalid_i;
  assign in_tready_o = out_tready_i;
  assign out_tuser_o = sof_q;
  assign out_tlast_o = line_end;
  logic beat;
  assign beat = in_tvalid_i && out_tready_i;

  logic unused;
  assign unused = ^{s_awaddr_i[31:8], s_araddr_i[31:8], s_wstrb_i, s_wdata_i[31:12]};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      line_beats_q <= '0;
      count_q <= '0;
      sof_q <= 1'b1;
      b_pending_q <= 1'b0;
      r_pending_q <= 1'b0;
      b_resp_q <= RespOkay;
      r_resp_q <= RespOkay;
      r_data_q <= '0;
    end else begin
      if (wr_en) begin
        b_pending_q <= 1'b1;
        if (s_awaddr_i[7:0] == 8'h08) begin
          line_beats_q <= s_wdata_i[11:0];
          count_q <= '0;
          sof_q <= 1'b1;
          b_resp_q <= RespOkay;
        end else begin
          b_resp_q <= RespSlvErr;
        end
      end else if (s_bready_i) begin
        b_pending_q <= 1'b0;
      end
      if (s_arready_o) begin
        r_pending_q <= 1'b1;
        r_data_q <= rd_mux;
        r_resp_q <= rd_hit ? RespOkay : RespSlvErr;
      end else if (s_rready_i) begin
        r_pending_q <= 1'b0;
      end
      if (beat && !wr_en) begin
        sof_q <= in_tlast_i;
        count_q <= (line_end || in_tlast_i) ? '0 : count_q + 12'd1;
      end
    end
  end
endmodule
