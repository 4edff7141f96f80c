// AXI4-Lite 1-to-N crossbar for the twin's PS side: the M_AXI_GP0 window of the Zynq PS, one 64 KiB slot per
// IP (slot n at BaseAddr + n * 2**SlotBits). Addresses outside the populated slots get DECERR, as the Zynq
// interconnect answers an unmapped address. One transaction per direction in flight: the PS issues register
// accesses one at a time through a UIO mapping anyway, and this keeps the decoder trivial.
`include "prim_axi_ports.svh"

module axil_xbar #(
  parameter int unsigned NumSlots = 8,
  parameter logic [NumSlots-1:0] SlotPresent = '1,
  parameter logic [31:0] BaseAddr = 32'h4000_0000,
  parameter int unsigned SlotBits = 16
) (
  input  logic clk_i,
  input  logic rst_ni,

  `PRIM_AXIL_S_PORTS,

  output logic [NumSlots-1:0][31:0] m_awaddr_o,
  output logic [NumSlots-1:0]       m_awvalid_o,
  input  logic [NumSlots-1:0]       m_awready_i,
  output logic [NumSlots-1:0][31:0] m_wdata_o,
  output logic [NumSlots-1:0][3:0]  m_wstrb_o,
  output logic [NumSlots-1:0]       m_wvalid_o,
  input  logic [NumSlots-1:0]       m_wready_i,
  input  logic [NumSlots-1:0][1:0]  m_bresp_i,
  input  logic [NumSlots-1:0]       m_bvalid_i,
  output logic [NumSlots-1:0]       m_bready_o,
  output logic [NumSlots-1:0][31:0] m_araddr_o,
  output logic [NumSlots-1:0]       m_arvalid_o,
  input  logic [NumSlots-1:0]       m_arready_i,
  input  logic [NumSlots-1:0][31:0] m_rdata_i,
  input  logic [NumSlots-1:0][1:0]  m_rresp_i,
  input  logic [NumSlots-1:0]       m_rvalid_i,
  output logic [NumSlots-1:0]       m_rready_o
);
  localparam int unsigned IdxW = NumSlots > 1 ? $clog2(NumSlots) : 1;
  localparam logic [1:0] RespDecErr = 2'b11;

  typedef enum logic [1:0] { StIdle, StFwd, StResp } state_e;

  // Decode: the slot index and whether that slot holds an IP.
  function automatic logic [IdxW:0] decode(input logic [31:0] addr);
    logic [31:0] rel;
    logic [31:0] idx;
    rel = addr - BaseAddr;
    idx = rel >> SlotBits;
    if (addr < BaseAddr || idx >= NumSlots) return {1'b0, {IdxW{1'b0}}};
    if (!SlotPresent[idx[IdxW-1:0]]) return {1'b0, {IdxW{1'b0}}};
    return {1'b1, idx[IdxW-1:0]};
  endfunction

  // ---------------- write path ----------------
  state_e            w_state_q, w_state_d;
  logic [IdxW-1:0]   w_slot_q, w_slot_d;
  logic [31:0]       w_addr_q, w_addr_d;
  logic [31:0]       w_data_q, w_data_d;
  logic [3:0]        w_strb_q, w_strb_d;
  logic              w_aw_done_q, w_aw_done_d;
  logic              w_w_done_q, w_w_done_d;
  logic [1:0]        w_resp_q, w_resp_d;
  logic [IdxW:0]     w_dec;

  assign w_dec = decode(s_awaddr_i);

  always_comb begin
    w_state_d   = w_state_q;
    w_slot_d    = w_slot_q;
    w_addr_d    = w_addr_q;
    w_data_d    = w_data_q;
    w_strb_d    = w_strb_q;
    w_aw_done_d = w_aw_done_q;
    w_w_done_d  = w_w_done_q;
    w_resp_d    = w_resp_q;
    s_awready_o = 1'b0;
    s_wready_o  = 1'b0;
    s_bvalid_o  = (w_state_q == StResp);
    s_bresp_o   = w_resp_q;
    m_awvalid_o = '0;
    m_wvalid_o  = '0;
    m_bready_o  = '0;
    for (int unsigned i = 0; i < NumSlots; i++) begin
      m_awaddr_o[i] = w_addr_q;
      m_wdata_o[i]  = w_data_q;
      m_wstrb_o[i]  = w_strb_q;
    end
    unique case (w_state_q)
      StIdle: begin
        if (s_awvalid_i && s_wvalid_i) begin
          s_awready_o = 1'b1;
          s_wready_o  = 1'b1;
          w_addr_d    = s_awaddr_i;
          w_data_d    = s_wdata_i;
          w_strb_d    = s_wstrb_i;
          w_slot_d    = w_dec[IdxW-1:0];
          w_aw_done_d = 1'b0;
          w_w_done_d  = 1'b0;
          if (w_dec[IdxW]) begin
            w_state_d = StFwd;
          end else begin
            w_resp_d  = RespDecErr;
            w_state_d = StResp;
          end
        end
      end
      StFwd: begin
        m_awvalid_o[w_slot_q] = !w_aw_done_q;
        m_wvalid_o[w_slot_q]  = !w_w_done_q;
        if (m_awready_i[w_slot_q]) w_aw_done_d = 1'b1;
        if (m_wready_i[w_slot_q])  w_w_done_d  = 1'b1;
        m_bready_o[w_slot_q] = w_aw_done_q && w_w_done_q;
        if (w_aw_done_q && w_w_done_q && m_bvalid_i[w_slot_q]) begin
          w_resp_d  = m_bresp_i[w_slot_q];
          w_state_d = StResp;
        end
      end
      StResp: begin
        if (s_bready_i) w_state_d = StIdle;
      end
      default: w_state_d = StIdle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      w_state_q   <= StIdle;
      w_slot_q    <= '0;
      w_addr_q    <= '0;
      w_data_q    <= '0;
      w_strb_q    <= '0;
      w_aw_done_q <= 1'b0;
      w_w_done_q  <= 1'b0;
      w_resp_q    <= '0;
    end else begin
      w_state_q   <= w_state_d;
      w_slot_q    <= w_slot_d;
      w_addr_q    <= w_addr_d;
      w_data_q    <= w_data_d;
      w_strb_q    <= w_strb_d;
      w_aw_done_q <= w_aw_done_d;
      w_w_done_q  <= w_w_done_d;
      w_resp_q    <= w_resp_d;
    end
  end

  // ---------------- read path ----------------
  state_e            r_state_q, r_state_d;
  logic [IdxW-1:0]   r_slot_q, r_slot_d;
  logic [31:0]       r_addr_q, r_addr_d;
  logic              r_ar_done_q, r_ar_done_d;
  logic [31:0]       r_data_q, r_data_d;
  logic [1:0]        r_resp_q, r_resp_d;
  logic [IdxW:0]     r_dec;

  assign r_dec = decode(s_araddr_i);

  always_comb begin
    r_state_d   = r_state_q;
    r_slot_d    = r_slot_q;
    r_addr_d    = r_addr_q;
    r_ar_done_d = r_ar_done_q;
    r_data_d    = r_data_q;
    r_resp_d    = r_resp_q;
    s_arready_o = 1'b0;
    s_rvalid_o  = (r_state_q == StResp);
    s_rdata_o   = r_data_q;
    s_rresp_o   = r_resp_q;
    m_arvalid_o = '0;
    m_rready_o  = '0;
    for (int unsigned i = 0; i < NumSlots; i++) m_araddr_o[i] = r_addr_q;
    unique case (r_state_q)
      StIdle: begin
        if (s_arvalid_i) begin
          s_arready_o = 1'b1;
          r_addr_d    = s_araddr_i;
          r_slot_d    = r_dec[IdxW-1:0];
          r_ar_done_d = 1'b0;
          if (r_dec[IdxW]) begin
            r_state_d = StFwd;
          end else begin
            r_data_d  = '0;
            r_resp_d  = RespDecErr;
            r_state_d = StResp;
          end
        end
      end
      StFwd: begin
        m_arvalid_o[r_slot_q] = !r_ar_done_q;
        if (m_arready_i[r_slot_q]) r_ar_done_d = 1'b1;
        m_rready_o[r_slot_q] = r_ar_done_q;
        if (r_ar_done_q && m_rvalid_i[r_slot_q]) begin
          r_data_d  = m_rdata_i[r_slot_q];
          r_resp_d  = m_rresp_i[r_slot_q];
          r_state_d = StResp;
        end
      end
      StResp: begin
        if (s_rready_i) r_state_d = StIdle;
      end
      default: r_state_d = StIdle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      r_state_q   <= StIdle;
      r_slot_q    <= '0;
      r_addr_q    <= '0;
      r_ar_done_q <= 1'b0;
      r_data_q    <= '0;
      r_resp_q    <= '0;
    end else begin
      r_state_q   <= r_state_d;
      r_slot_q    <= r_slot_d;
      r_addr_q    <= r_addr_d;
      r_ar_done_q <= r_ar_done_d;
      r_data_q    <= r_data_d;
      r_resp_q    <= r_resp_d;
    end
  end
endmodule
