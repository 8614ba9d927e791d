`timescale 1ns/1ns
// relu_dwc_top: relu_simd (2 lanes x 8 bits) -> axis_dwc (16 x 16 bits -> 256 bits), two
// stages of the simulator's network. The internal ReLU -> DWC stream is mirrored on the
// outputs relu_tdata / relu_tvalid / relu_tready (relu_tready is the DWC's in_tready).
//
// Timing contract (edge = rising edge of clk; a transaction = tvalid && tready at an edge):
//  * ReLU: LATENCY register stages (default 2), II = 1, full back-pressure; never stalled,
//    input transaction at edge t -> relu transaction at edge t + LATENCY. BUBBLE = 1:
//    in_tready is low for exactly one cycle after the first word of each pixel
//    (WORDS_PER_PIXEL = 16 words) is accepted.
//  * DWC: registered output; never stalled, 16th relu transaction of a group at edge t
//    -> out transaction at edge t + 1; II = 1 on its input while out_tready is high.
//  * Never stalled, one frame of 8192 words: last relu edge - first in edge + 1 =
//    8192 + LATENCY (+ 512 with BUBBLE = 1); last out edge - first relu edge + 1 = 8193.
module relu_dwc_top #(
  parameter integer LATENCY         = 2,
  parameter integer BUBBLE          = 0,
  parameter integer WORDS_PER_PIXEL = 16
) (
  input  wire         clk,
  input  wire         rst,
  input  wire [15:0]  in_tdata,
  input  wire         in_tvalid,
  output wire         in_tready,
  output wire [15:0]  relu_tdata,
  output wire         relu_tvalid,
  output wire         relu_tready,
  output wire [255:0] out_tdata,
  output wire         out_tvalid,
  input  wire         out_tready
);
  relu_simd #(
    .LANES(2), .LANE_BITS(8), .LATENCY(LATENCY), .BUBBLE(BUBBLE),
    .WORDS_PER_PIXEL(WORDS_PER_PIXEL)
  ) u_relu (
    .clk(clk), .rst(rst),
    .in_tdata(in_tdata), .in_tvalid(in_tvalid), .in_tready(in_tready),
    .out_tdata(relu_tdata), .out_tvalid(relu_tvalid), .out_tready(relu_tready)
  );

  axis_dwc #(.IN_W(16), .RATIO(16)) u_dwc (
    .clk(clk), .rst(rst),
    .in_tdata(relu_tdata), .in_tvalid(relu_tvalid), .in_tready(relu_tready),
    .out_tdata(out_tdata), .out_tvalid(out_tvalid), .out_tready(out_tready)
  );
endmodule
