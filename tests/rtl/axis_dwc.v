`timescale 1ns/1ns
// axis_dwc: AXI-stream data-width converter, RATIO words of IN_W bits -> one word of
// RATIO*IN_W bits; the first input word of a group goes to the output's lowest bits
// (bits [IN_W-1:0]), the last to the highest (16 x 16 bits -> 256 bits: word 15 in [255:240]).
//
// Timing contract (edge = rising edge of clk; a transaction = tvalid && tready at an edge):
//  * Registered output: out_tvalid rises the cycle after the group's RATIO-th input word
//    is accepted: never stalled, last input transaction at edge t -> output transaction
//    at edge t + 1.
//  * No throughput loss: the RATIO-1 first words of a group only go to a shift register,
//    and the last word is accepted whenever the output register is empty or is taken at
//    the same edge (in_tready = !last || !out_tvalid || out_tready); so with out_tready
//    high the input side runs at II = 1 (RATIO input words per output word).
//  * rst (synchronous, active high) drops the partial group and out_tvalid; in_tready is
//    low while rst is high.
module axis_dwc #(
  parameter integer IN_W  = 16,
  parameter integer RATIO = 16       // >= 2
) (
  input  wire                  clk,
  input  wire                  rst,
  input  wire [IN_W-1:0]       in_tdata,
  input  wire                  in_tvalid,
  output wire                  in_tready,
  output reg  [RATIO*IN_W-1:0] out_tdata,
  output reg                   out_tvalid,
  input  wire                  out_tready
);
  localparam integer CW = $clog2(RATIO);
  localparam integer LAST_I = RATIO - 1;
  localparam [CW-1:0] LAST = LAST_I[CW-1:0];

  reg [(RATIO-1)*IN_W-1:0] shift;    // words 0..RATIO-2 of the group, word 0 lowest when full
  reg [CW-1:0]             count;    // words of the current group accepted so far
  wire last = (count == LAST);

  assign in_tready = !rst && (!last || !out_tvalid || out_tready);
  wire accept = in_tvalid && in_tready;

  always @(posedge clk) begin
    if (rst) begin
      count      <= {CW{1'b0}};
      out_tvalid <= 1'b0;
    end else begin
      if (out_tvalid && out_tready) out_tvalid <= 1'b0;
      if (accept) begin
        if (last) begin
          out_tdata  <= {in_tdata, shift};
          out_tvalid <= 1'b1;
          count      <= {CW{1'b0}};
        end else begin
          shift <= {in_tdata, shift[(RATIO-1)*IN_W-1:IN_W]};
          count <= count + 1'b1;
        end
      end
    end
  end
endmodule
