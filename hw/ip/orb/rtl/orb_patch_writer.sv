// orb_patch_writer: writes the per-keypoint records (1 beat for Harris, 6 for describe) to consecutive addresses
// from out_addr over the AXI write channels, one burst per record, split where a record would cross a 4 KiB page.
// AW is issued before its W beats (the HP port takes W only for an accepted AW); B responses are always accepted
// and counted, so the run ends only when every write is acknowledged. Any BRESP other than OKAY is reported.
module orb_patch_writer (
  input  logic            clk_i,
  input  logic            rst_i,
  input  logic            start_i,    // new run: records go to base_i onwards
  input  logic [31:0]     base_i,
  // records
  input  logic            rec_valid_i,
  output logic            rec_ready_o,
  input  logic [2:0]      rec_beats_i,   // 1 or 6
  input  logic [383:0]     rec_data_i,   // beat i at [64i +: 64]
  // AXI write channels
  output logic [31:0]     m_awaddr_o,
  output logic [7:0]      m_awlen_o,
  output logic            m_awvalid_o,
  input  logic            m_awready_i,
  output logic [63:0]     m_wdata_o,
  output logic [7:0]      m_wstrb_o,
  output logic            m_wlast_o,
  output logic            m_wvalid_o,
  input  logic            m_wready_i,
  input  logic [1:0]      m_bresp_i,
  input  logic            m_bvalid_i,
  output logic            m_bready_o,
  // status
  output logic            idle_o,     // no record held and every write acknowledged
  output logic            error_o     // some BRESP != OKAY since start_i
);

  typedef enum logic [1:0] {WIdle, WAddr, WData} state_e;
  state_e state_q;

  logic [383:0] data_q;
  logic [31:0] ptr_q;          // address of the next beat
  logic [2:0]  beat_q;         // index of the next beat of the record
  logic [2:0]  beats_q;        // beats of the record
  logic [2:0]  part_left_q;    // beats left in the current burst
  logic [4:0]  outstanding_q;  // bursts awaiting B
  logic        error_q;

  // Beats of the record still to send, capped at the end of the 4 KiB page.
  logic [2:0]  remaining;
  logic [9:0]  page_room;
  logic [2:0]  part;
  assign remaining = beats_q - beat_q;
  assign page_room = 10'd512 - {1'b0, ptr_q[11:3]};
  assign part = (10'(remaining) > page_room) ? page_room[2:0] : remaining;

  logic aw_fire, w_fire, b_fire;
  assign aw_fire = m_awvalid_o && m_awready_i;
  assign w_fire = m_wvalid_o && m_wready_i;
  assign b_fire = m_bvalid_i;

  always_ff @(posedge clk_i) begin
    if (rst_i) begin
      state_q <= WIdle;
      data_q <= '0;
      ptr_q <= '0;
      beat_q <= '0;
      beats_q <= '0;
      part_left_q <= '0;
      outstanding_q <= '0;
      error_q <= 1'b0;
    end else begin
      outstanding_q <= outstanding_q + {4'd0, aw_fire} - {4'd0, b_fire};
      if (b_fire && m_bresp_i != 2'b00) error_q <= 1'b1;
      if (start_i) begin
        ptr_q <= base_i;
        error_q <= 1'b0;
      end
      unique case (state_q)
        WIdle: begin
          if (rec_valid_i) begin
            data_q <= rec_data_i;
            beats_q <= rec_beats_i;
            beat_q <= '0;
            state_q <= WAddr;
          end
        end
        WAddr: begin
          if (aw_fire) begin
            part_left_q <= part;
            state_q <= WData;
          end
        end
        WData: begin
          if (w_fire) begin
            ptr_q <= ptr_q + 32'd8;
            beat_q <= beat_q + 3'd1;
            part_left_q <= part_left_q - 3'd1;
            if (part_left_q == 3'd1) state_q <= (beat_q + 3'd1 == beats_q) ? WIdle : WAddr;
          end
        end
        default: state_q <= WIdle;
      endcase
    end
  end

  assign rec_ready_o = state_q == WIdle;
  // A full B counter holds the next AW (never reached with the HP port's own limit, kept for safety).
  assign m_awvalid_o = state_q == WAddr && outstanding_q != 5'd31;
  assign m_awaddr_o = ptr_q;
  assign m_awlen_o = {5'd0, part - 3'd1};
  assign m_wvalid_o = state_q == WData;
  assign m_wdata_o = data_q[{beat_q, 6'd0} +: 64];
  assign m_wstrb_o = 8'hFF;
  assign m_wlast_o = part_left_q == 3'd1;
  assign m_bready_o = 1'b1;
  assign idle_o = state_q == WIdle && outstanding_q == 5'd0;
  assign error_o = error_q;

endmodule
