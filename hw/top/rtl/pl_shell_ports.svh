// The port list every twin PL top shares (included inside the top's port list, after its own parameters): the
// PS side of the Zynq as the C++ harness (sim/pl/pl_twin_impl.h) drives it. One list for every top, so that one
// harness template steps any of them and a port change is made once.
//   module pl_<name>_top #(...) (
//   `include "pl_shell_ports.svh"
//   );
  input  logic clk_i,
  input  logic rst_ni,
  // twin-only configuration and fault injection (not board signals)
  input  logic [4:0] cfg_len_width_i,
  input  logic       fault_drop_tlast_i,

  // PS M_AXI_GP0 (AXI4-Lite subset)
  input  logic [31:0] gp0_awaddr_i,
  input  logic        gp0_awvalid_i,
  output logic        gp0_awready_o,
  input  logic [31:0] gp0_wdata_i,
  input  logic [3:0]  gp0_wstrb_i,
  input  logic        gp0_wvalid_i,
  output logic        gp0_wready_o,
  output logic [1:0]  gp0_bresp_o,
  output logic        gp0_bvalid_o,
  input  logic        gp0_bready_i,
  input  logic [31:0] gp0_araddr_i,
  input  logic        gp0_arvalid_i,
  output logic        gp0_arready_o,
  output logic [31:0] gp0_rdata_o,
  output logic [1:0]  gp0_rresp_o,
  output logic        gp0_rvalid_o,
  input  logic        gp0_rready_i,

  // PS S_AXI_HP0 (64-bit)
  output logic [31:0] hp0_araddr_o,
  output logic [7:0]  hp0_arlen_o,
  output logic        hp0_arvalid_o,
  input  logic        hp0_arready_i,
  input  logic [63:0] hp0_rdata_i,
  input  logic [1:0]  hp0_rresp_i,
  input  logic        hp0_rlast_i,
  input  logic        hp0_rvalid_i,
  output logic        hp0_rready_o,
  output logic [31:0] hp0_awaddr_o,
  output logic [7:0]  hp0_awlen_o,
  output logic        hp0_awvalid_o,
  input  logic        hp0_awready_i,
  output logic [63:0] hp0_wdata_o,
  output logic [7:0]  hp0_wstrb_o,
  output logic        hp0_wlast_o,
  output logic        hp0_wvalid_o,
  input  logic        hp0_wready_i,
  input  logic [1:0]  hp0_bresp_i,
  input  logic        hp0_bvalid_i,
  output logic        hp0_bready_o,

  // PS IRQ_F2P: bit n is the interrupt of slot n
  output logic [15:0] irq_o
