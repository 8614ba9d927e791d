`timescale 1ns/1ps
// An Icarus Verilog testbench of relu_dwc_top (the other simulator whose VCD crosscheck
// --rtl-vcd reads in the tests): feeds +in=FILE ($readmemh, +words=N of them, the ReLU's
// input of one or more frames) at full rate — a word a cycle, out_tready always 1 — and
// dumps everything under tb to +vcd=FILE. Driven by nonblocking assignments on the rising
// edge, so in the VCD the inputs change in the edge's own time step: the values before it
// are the ones sampled. Exit: $finish once all N/16 output words came; $fatal after 4N cycles.
module tb;
  localparam integer MAX_WORDS = 1 << 20;
  reg clk = 1'b0, rst = 1'b1;
  always #5 clk = ~clk;

  reg [15:0] mem [0:MAX_WORDS-1];
  reg [1023:0] in_path, vcd_path;
  integer words, sent = 0, received = 0;

  reg  [15:0]  in_tdata = 16'h0;
  reg          in_tvalid = 1'b0;
  wire         in_tready;
  wire [15:0]  relu_tdata;
  wire         relu_tvalid, relu_tready;
  wire [255:0] out_tdata;
  wire         out_tvalid;
  reg          out_tready = 1'b1;

  relu_dwc_top dut (
    .clk(clk), .rst(rst),
    .in_tdata(in_tdata), .in_tvalid(in_tvalid), .in_tready(in_tready),
    .relu_tdata(relu_tdata), .relu_tvalid(relu_tvalid), .relu_tready(relu_tready),
    .out_tdata(out_tdata), .out_tvalid(out_tvalid), .out_tready(out_tready)
  );

  initial begin
    if (!$value$plusargs("in=%s", in_path) || !$value$plusargs("vcd=%s", vcd_path) ||
        !$value$plusargs("words=%d", words)) begin
      $display("usage: vvp relu_dwc_tb.vvp +in=IN.hex +words=N +vcd=OUT.vcd");
      $fatal(1);
    end
    $readmemh(in_path, mem, 0, words - 1);
    $dumpfile(vcd_path);
    $dumpvars(0, tb);
    repeat (4) @(posedge clk);
    rst <= 1'b0;
  end

  always @(posedge clk) begin
    if (!rst) begin
      if (!in_tvalid && sent == 0) begin
        in_tdata <= mem[0];
        in_tvalid <= 1'b1;
      end else if (in_tvalid && in_tready) begin
        sent = sent + 1;
        if (sent < words) in_tdata <= mem[sent];
        else in_tvalid <= 1'b0;
      end
      if (out_tvalid && out_tready) begin
        received = received + 1;
        if (received == words / 16) #20 $finish;
      end
    end
  end

  initial begin
    #1;
    wait (words > 0);
    #(40 * words + 1000);
    $display("relu_dwc_tb: %0d of %0d output words after %0d cycles", received, words / 16, 4 * words);
    $fatal(1);
  end
endmodule
