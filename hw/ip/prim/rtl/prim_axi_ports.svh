// Port lists and connection lists that every covis AXI block repeats, written once. Include this header before
// the module and use the macros inside a port list or an instance's connection list:
//
//   module x_accel #(parameter int unsigned C_S_AXI_CONTROL_ADDR_WIDTH = 7,
//                    parameter int unsigned C_S_AXI_CONTROL_DATA_WIDTH = 32) (
//     `PRIM_HLS_CTRL_PORTS,
//     `PRIM_HLS_GMEM_PORTS
//   );
//
// Two naming conventions meet here, on purpose:
//   - the accelerator tops keep the port names of a Vitis HLS export (ap_clk, ap_rst_n, s_axi_control_*,
//     interrupt, m_axi_gmem_*), so one driver serves the RTL and a vendor export and a block design can swap them;
//   - the blocks inside (cores, DMA, crossbar, arbiter) use lowRISC names (s_*_i / m_*_o).
// The PRIM_*_CONNECT macros join the two: an HLS-named top port list onto a lowRISC-named instance.
//
// The macros expand to plain comma-separated text (no trailing comma), so a port list or connection list reads
// `PRIM_X_PORTS, <own ports>` or `<own ports>, `PRIM_X_PORTS`. Comments cannot live inside a multi-line macro,
// so the signals are described here:
//   PRIM_HLS_CTRL_PORTS    ap_clk, ap_rst_n, the AXI4-Lite "control" slave (ap_ctrl_hs block and arguments;
//                          address width C_S_AXI_CONTROL_ADDR_WIDTH, data width C_S_AXI_CONTROL_DATA_WIDTH, both
//                          parameters of the including module) and the `interrupt` output.
//   PRIM_HLS_CTRL_CONNECT  the s_axi_control_* ports and `interrupt` onto a regtool register block (<ip>_reg_top:
//                          s_axi_*_i/_o, interrupt_o); clock, reset and the ap_* handshake stay at the instance,
//                          since the tops differ there.
//   PRIM_HLS_GMEM_PORTS    the 64-bit AXI4 master m_axi_gmem (32-bit address; only the signals a Zynq HP port
//                          needs: no ID, cache, prot, qos, user).
//   PRIM_HLS_GMEM_CONNECT  m_axi_gmem_* onto an instance's PRIM_AXI_M_PORTS; PRIM_HLS_GMEM_TIE_OFF drives the
//                          constant burst signals (8-byte beats, INCR bursts).
//   PRIM_AXI_M_PORTS       the same 64-bit AXI master with lowRISC names (m_araddr_o ... m_bready_o).
//   PRIM_AXIL_S_PORTS      a 32-bit AXI4-Lite slave with lowRISC names (s_awaddr_i ... s_rready_i), 32-bit address.
// The ap_ctrl_hs handshake between an accelerator top, its register block and its core:
//   PRIM_HLS_AP_SIGNALS    (in the top's body) rst_q, the one register that turns ap_rst_n into the synchronous
//                          active-high reset of every block (so synthesis does not invert it per flip-flop), and the
//                          ap_start / ap_done / ap_idle / ap_ready nets.
//   PRIM_HLS_REGS_CONNECT  the register block's clock, reset, control port and ap_* handshake.
//   PRIM_AP_CTRL_PORTS     a core's clk_i, rst_i and handshake (start_i; done_o, idle_o, ready_o);
//   PRIM_HLS_CORE_CONNECT  joins them to the top's ap_clk, rst_q and ap_* nets.
`ifndef PRIM_AXI_PORTS_SVH
`define PRIM_AXI_PORTS_SVH

`define PRIM_HLS_CTRL_PORTS \
  input  logic                                    ap_clk, \
  input  logic                                    ap_rst_n, \
  input  logic                                    s_axi_control_AWVALID, \
  output logic                                    s_axi_control_AWREADY, \
  input  logic [C_S_AXI_CONTROL_ADDR_WIDTH-1:0]   s_axi_control_AWADDR, \
  input  logic                                    s_axi_control_WVALID, \
  output logic                                    s_axi_control_WREADY, \
  input  logic [C_S_AXI_CONTROL_DATA_WIDTH-1:0]   s_axi_control_WDATA, \
  input  logic [C_S_AXI_CONTROL_DATA_WIDTH/8-1:0] s_axi_control_WSTRB, \
  input  logic                                    s_axi_control_ARVALID, \
  output logic                                    s_axi_control_ARREADY, \
  input  logic [C_S_AXI_CONTROL_ADDR_WIDTH-1:0]   s_axi_control_ARADDR, \
  output logic                                    s_axi_control_RVALID, \
  input  logic                                    s_axi_control_RREADY, \
  output logic [C_S_AXI_CONTROL_DATA_WIDTH-1:0]   s_axi_control_RDATA, \
  output logic [1:0]                              s_axi_control_RRESP, \
  output logic                                    s_axi_control_BVALID, \
  input  logic                                    s_axi_control_BREADY, \
  output logic [1:0]                              s_axi_control_BRESP, \
  output logic                                    interrupt

`define PRIM_HLS_CTRL_CONNECT \
    .s_axi_awvalid_i (s_axi_control_AWVALID), \
    .s_axi_awready_o (s_axi_control_AWREADY), \
    .s_axi_awaddr_i  (s_axi_control_AWADDR), \
    .s_axi_wvalid_i  (s_axi_control_WVALID), \
    .s_axi_wready_o  (s_axi_control_WREADY), \
    .s_axi_wdata_i   (s_axi_control_WDATA), \
    .s_axi_wstrb_i   (s_axi_control_WSTRB), \
    .s_axi_bvalid_o  (s_axi_control_BVALID), \
    .s_axi_bready_i  (s_axi_control_BREADY), \
    .s_axi_bresp_o   (s_axi_control_BRESP), \
    .s_axi_arvalid_i (s_axi_control_ARVALID), \
    .s_axi_arready_o (s_axi_control_ARREADY), \
    .s_axi_araddr_i  (s_axi_control_ARADDR), \
    .s_axi_rvalid_o  (s_axi_control_RVALID), \
    .s_axi_rready_i  (s_axi_control_RREADY), \
    .s_axi_rdata_o   (s_axi_control_RDATA), \
    .s_axi_rresp_o   (s_axi_control_RRESP), \
    .interrupt_o     (interrupt)

`define PRIM_HLS_GMEM_PORTS \
  output logic [31:0] m_axi_gmem_ARADDR, \
  output logic [7:0]  m_axi_gmem_ARLEN, \
  output logic [2:0]  m_axi_gmem_ARSIZE, \
  output logic [1:0]  m_axi_gmem_ARBURST, \
  output logic        m_axi_gmem_ARVALID, \
  input  logic        m_axi_gmem_ARREADY, \
  input  logic [63:0] m_axi_gmem_RDATA, \
  input  logic [1:0]  m_axi_gmem_RRESP, \
  input  logic        m_axi_gmem_RLAST, \
  input  logic        m_axi_gmem_RVALID, \
  output logic        m_axi_gmem_RREADY, \
  output logic [31:0] m_axi_gmem_AWADDR, \
  output logic [7:0]  m_axi_gmem_AWLEN, \
  output logic [2:0]  m_axi_gmem_AWSIZE, \
  output logic [1:0]  m_axi_gmem_AWBURST, \
  output logic        m_axi_gmem_AWVALID, \
  input  logic        m_axi_gmem_AWREADY, \
  output logic [63:0] m_axi_gmem_WDATA, \
  output logic [7:0]  m_axi_gmem_WSTRB, \
  output logic        m_axi_gmem_WLAST, \
  output logic        m_axi_gmem_WVALID, \
  input  logic        m_axi_gmem_WREADY, \
  input  logic [1:0]  m_axi_gmem_BRESP, \
  input  logic        m_axi_gmem_BVALID, \
  output logic        m_axi_gmem_BREADY

`define PRIM_HLS_GMEM_CONNECT \
    .m_araddr_o  (m_axi_gmem_ARADDR), \
    .m_arlen_o   (m_axi_gmem_ARLEN), \
    .m_arvalid_o (m_axi_gmem_ARVALID), \
    .m_arready_i (m_axi_gmem_ARREADY), \
    .m_rdata_i   (m_axi_gmem_RDATA), \
    .m_rresp_i   (m_axi_gmem_RRESP), \
    .m_rlast_i   (m_axi_gmem_RLAST), \
    .m_rvalid_i  (m_axi_gmem_RVALID), \
    .m_rready_o  (m_axi_gmem_RREADY), \
    .m_awaddr_o  (m_axi_gmem_AWADDR), \
    .m_awlen_o   (m_axi_gmem_AWLEN), \
    .m_awvalid_o (m_axi_gmem_AWVALID), \
    .m_awready_i (m_axi_gmem_AWREADY), \
    .m_wdata_o   (m_axi_gmem_WDATA), \
    .m_wstrb_o   (m_axi_gmem_WSTRB), \
    .m_wlast_o   (m_axi_gmem_WLAST), \
    .m_wvalid_o  (m_axi_gmem_WVALID), \
    .m_wready_i  (m_axi_gmem_WREADY), \
    .m_bresp_i   (m_axi_gmem_BRESP), \
    .m_bvalid_i  (m_axi_gmem_BVALID), \
    .m_bready_o  (m_axi_gmem_BREADY)

`define PRIM_HLS_GMEM_TIE_OFF \
  assign m_axi_gmem_ARSIZE  = 3'd3; \
  assign m_axi_gmem_ARBURST = 2'b01; \
  assign m_axi_gmem_AWSIZE  = 3'd3; \
  assign m_axi_gmem_AWBURST = 2'b01;

`define PRIM_AXI_M_PORTS \
  output logic [31:0] m_araddr_o, \
  output logic [7:0]  m_arlen_o, \
  output logic        m_arvalid_o, \
  input  logic        m_arready_i, \
  input  logic [63:0] m_rdata_i, \
  input  logic [1:0]  m_rresp_i, \
  input  logic        m_rlast_i, \
  input  logic        m_rvalid_i, \
  output logic        m_rready_o, \
  output logic [31:0] m_awaddr_o, \
  output logic [7:0]  m_awlen_o, \
  output logic        m_awvalid_o, \
  input  logic        m_awready_i, \
  output logic [63:0] m_wdata_o, \
  output logic [7:0]  m_wstrb_o, \
  output logic        m_wlast_o, \
  output logic        m_wvalid_o, \
  input  logic        m_wready_i, \
  input  logic [1:0]  m_bresp_i, \
  input  logic        m_bvalid_i, \
  output logic        m_bready_o

`define PRIM_AXIL_S_PORTS \
  input  logic [31:0] s_awaddr_i, \
  input  logic        s_awvalid_i, \
  output logic        s_awready_o, \
  input  logic [31:0] s_wdata_i, \
  input  logic [3:0]  s_wstrb_i, \
  input  logic        s_wvalid_i, \
  output logic        s_wready_o, \
  output logic [1:0]  s_bresp_o, \
  output logic        s_bvalid_o, \
  input  logic        s_bready_i, \
  input  logic [31:0] s_araddr_i, \
  input  logic        s_arvalid_i, \
  output logic        s_arready_o, \
  output logic [31:0] s_rdata_o, \
  output logic [1:0]  s_rresp_o, \
  output logic        s_rvalid_o, \
  input  logic        s_rready_i

`define PRIM_HLS_AP_SIGNALS \
  logic rst_q; \
  always_ff @(posedge ap_clk) rst_q <= !ap_rst_n; \
  logic ap_start, ap_done, ap_idle, ap_ready;

`define PRIM_HLS_REGS_CONNECT \
    .clk_i           (ap_clk), \
    .rst_i           (rst_q), \
    `PRIM_HLS_CTRL_CONNECT, \
    .ap_start_o      (ap_start), \
    .ap_done_i       (ap_done), \
    .ap_idle_i       (ap_idle), \
    .ap_ready_i      (ap_ready)

`define PRIM_AP_CTRL_PORTS \
  input  logic clk_i, \
  input  logic rst_i, \
  input  logic start_i, \
  output logic done_o, \
  output logic idle_o, \
  output logic ready_o

`define PRIM_HLS_CORE_CONNECT \
    .clk_i   (ap_clk), \
    .rst_i   (rst_q), \
    .start_i (ap_start), \
    .done_o  (ap_done), \
    .idle_o  (ap_idle), \
    .ready_o (ap_ready)

`endif  // PRIM_AXI_PORTS_SVH
