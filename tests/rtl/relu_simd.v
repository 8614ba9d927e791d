`timescale 1ns/1ns
// relu_simd: SIMD ReLU on an AXI-stream, LANES lanes of LANE_BITS-bit two's-complement
// fixed-point values (lane 0 in bits [LANE_BITS-1:0]); out lane = (lane < 0) ? 0 : lane.
//
// Timing contract (edge = rising edge of clk; a transaction = tvalid && tready at an edge):
//  * LATENCY (>= 1, default 2) register stages, II = 1, full AXI-stream back-pressure:
//    stage i takes a new word when it is empty or its word moves on at the same edge
//    (ready_i = !valid_i || ready_{i+1}), so no word is lost or duplicated under any
//    pattern of in_tvalid / out_tready.
//  * Never stalled: an input transaction at edge t gives the output transaction of that
//    word at edge t + LATENCY (stage 0 loads at t, stage LATENCY-1 at t + LATENCY - 1,
//    out_tvalid is high before edge t + LATENCY).
//  * BUBBLE = 1: the cycle after the first word of each pixel (WORDS_PER_PIXEL words,
//    default 16, counted from reset) is accepted, in_tready is low for exactly that one
//    cycle; so one edge is lost per pixel: 512 pixels of 16 words -> 8192 + 512 edges.
//    BUBBLE = 0: no bubble.
//  * rst (synchronous, active high) empties the pipeline; in_tready is low while rst is high.
module relu_simd #(
  parameter integer LANES           = 2,
  parameter integer LANE_BITS       = 8,
  parameter integer LATENCY         = 2,
  parameter integer BUBBLE          = 0,
  parameter integer WORDS_PER_PIXEL = 16
) (
  input  wire                       clk,
  input  wire                       rst,
  input  wire [LANES*LANE_BITS-1:0] in_tdata,
  input  wire                       in_tvalid,
  output wire                       in_tready,
  output wire [LANES*LANE_BITS-1:0] out_tdata,
  output wire                       out_tvalid,
  input  wire                       out_tready
);
  localparam integer W = LANES * LANE_BITS;

  // ReLU of the input word (combinational, registered by stage 0).
  wire [W-1:0] relu_in;
  genvar l;
  generate
    for (l = 0; l < LANES; l = l + 1) begin : g_lane
      assign relu_in[l*LANE_BITS +: LANE_BITS] =
        in_tdata[l*LANE_BITS + LANE_BITS - 1] ? {LANE_BITS{1'b0}} : in_tdata[l*LANE_BITS +: LANE_BITS];
    end
  endgenerate

  reg  [LATENCY*W-1:0] stage_data;   // stage i in bits [i*W +: W]
  reg  [LATENCY-1:0]   stage_valid;
  // stage_ready[i]: stage i loads at this edge (a chain, not a loop: split_var for Verilator)
  wire [LATENCY:0]     stage_ready /* verilator split_var */;
  assign stage_ready[LATENCY] = out_tready;

  wire bubble;                       // 1: the bubble cycle (in_tready forced low)
  assign in_tready = !rst && stage_ready[0] && !bubble;
  wire accept = in_tvalid && in_tready;

  genvar i;
  generate
    for (i = 0; i < LATENCY; i = i + 1) begin : g_stage
      assign stage_ready[i] = !stage_valid[i] || stage_ready[i+1];
      if (i == 0) begin : g_first
        always @(posedge clk) begin
          if (rst) begin
            stage_valid[0] <= 1'b0;
          end else if (stage_ready[0]) begin
            stage_valid[0] <= accept;
            if (accept) stage_data[0 +: W] <= relu_in;
          end
        end
      end else begin : g_next
        always @(posedge clk) begin
          if (rst) begin
            stage_valid[i] <= 1'b0;
          end else if (stage_ready[i]) begin
            stage_valid[i] <= stage_valid[i-1];
            if (stage_valid[i-1]) stage_data[i*W +: W] <= stage_data[(i-1)*W +: W];
          end
        end
      end
    end
  endgenerate

  assign out_tdata  = stage_data[(LATENCY-1)*W +: W];
  assign out_tvalid = stage_valid[LATENCY-1];

  generate
    if (BUBBLE != 0) begin : g_bubble
      localparam integer CW = (WORDS_PER_PIXEL > 1) ? $clog2(WORDS_PER_PIXEL) : 1;
      localparam integer LAST_I = WORDS_PER_PIXEL - 1;
      localparam [CW-1:0] LAST = LAST_I[CW-1:0];
      reg [CW-1:0] pixel_word;       // index in its pixel of the next word to accept
      reg          bubble_r;
      always @(posedge clk) begin
        if (rst) begin
          pixel_word <= {CW{1'b0}};
          bubble_r   <= 1'b0;
        end else begin
          bubble_r <= 1'b0;
          if (accept) begin
            bubble_r   <= (pixel_word == {CW{1'b0}});
            pixel_word <= (pixel_word == LAST) ? {CW{1'b0}} : pixel_word + 1'b1;
          end
        end
      end
      assign bubble = bubble_r;
    end else begin : g_no_bubble
      assign bubble = 1'b0;
    end
  endgenerate
endmodule
