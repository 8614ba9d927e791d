# PointMLP-Lite on the ZC706 (XC7Z045) — the default hardware configuration.
# Values the paper states: 100 MHz, 8-bit weights and activations, X = 4 kNN PEs, the
# library's LFSR (16 bits, taps 0/2/3/5, seed 42). Where it is silent (per-layer PE/SIMD,
# the integer bits of each format, FIFO depths, loop latencies) the choices are ours and
# documented in docs/hw-config.md: every MVAU is folded to take at most the first
# grouper's ~557 k cycles a frame, the pipeline's unavoidable bottleneck under the
# section 8 loop model (the ideal schedule; as written, docs/schedules.md).
name: zc706-pointmlp-lite
device: xc7z045
clock_mhz: 100
model: ../models/pointmlp_lite.yaml
latency_defaults: latency_defaults.yaml
# Where cycles come from (docs/schedules.md): `as-written` times the library's loops as the
# tool builds them (its pragmas and partitions), `ideal` is spec section 8 (every loop at
# II 1), `report` plays synthesis reports (`calibrate --csynth ... --write-hw`). A stage's
# `latency:` entry may choose its own. The library's README asks for Vivado HLS.
schedule: as-written
hls_tool: vivado-hls-2019.2
operator_latency: operator_latency.yaml
# The library's MVAUs type their output ap_fixed<W,I,AP_RND_ZERO,AP_WRAP> (spec section 10):
# where a layer's output format needs other modes (trained weights' RND_CONV/SAT), `requant`
# emits the accumulator and inserts a <layer>.requant stage, `strict` refuses, `any`
# simulates the formats as given (docs/library-compat.md).
library: requant

formats:
  point: ap_fixed<8,2,AP_RND_CONV,AP_SAT>          # input quantizer: coordinates in [-2, 2)
  activation: ap_fixed<8,3,AP_RND_ZERO,AP_WRAP>     # every feature stream
  weight: ap_fixed<8,1,AP_RND_ZERO,AP_WRAP>
  bias: ap_fixed<8,3,AP_RND_ZERO,AP_WRAP>
  score: ap_fixed<8,3,AP_RND_ZERO,AP_WRAP>          # classifier output
  mul: exact                                        # the exact product of input and weight
  acc_width: 32                                     # accumulator bits, mul's fraction bits
  label_bits: 8

knn: {pes: 4, distance: "ap_fixed<32,22>", inf: 10000}
lfsr: {seed_width: 16, taps: [0, 2, 3, 5], seed: 42}
fifo: {default_depth: auto}

# PE x SIMD per MVAU layer. NF*SF*pixels = cycles a frame (spec section 8). relu_simd:
# lanes of the ReLU after the layer (default: the layer's PE); wider lanes before a
# max-pool keep the library's II = SF pooling loop (SF*SF cycles a pixel) off the
# critical path.
layers:
  embed:          {pe: 2, simd: 3}     #  512 px x 16 x 1   =   8 k
  s1.transfer:    {pe: 4, simd: 8}     # 4096 px x 16 x 8   = 524 k
  s1.pre0.net1:   {pe: 4, simd: 8}
  s1.pre0.net2:   {pe: 4, simd: 8, relu_simd: 16}   # 16 lanes into the neighbour max
  s1.pos0.net1:   {pe: 1, simd: 2}     #  256 px x 64 x 32  = 524 k
  s1.pos0.net2:   {pe: 1, simd: 2}
  s2.transfer:    {pe: 8, simd: 8}     # 2048 px x 16 x 16  = 524 k
  s2.pre0.net1:   {pe: 8, simd: 8}
  s2.pre0.net2:   {pe: 8, simd: 8, relu_simd: 16}
  s2.pos0.net1:   {pe: 2, simd: 2}     #  128 px x 64 x 64  = 524 k
  s2.pos0.net2:   {pe: 2, simd: 2}
  s3.transfer:    {pe: 8, simd: 16}    # 1024 px x 32 x 16  = 524 k
  s3.pre0.net1:   {pe: 8, simd: 16}
  s3.pre0.net2:   {pe: 8, simd: 16}
  s3.pre1.net1:   {pe: 8, simd: 16}
  s3.pre1.net2:   {pe: 8, simd: 16, relu_simd: 32}
  s3.pos0.net1:   {pe: 2, simd: 4}     #   64 px x 128 x 64 = 524 k
  s3.pos0.net2:   {pe: 2, simd: 4}
  s3.pos1.net1:   {pe: 2, simd: 4}
  s3.pos1.net2:   {pe: 2, simd: 4}
  s4.transfer:    {pe: 8, simd: 16}    #  512 px x 32 x 32  = 524 k
  s4.pre0.net1:   {pe: 8, simd: 8}     #  512 px x 32 x 32  = 524 k
  s4.pre0.net2:   {pe: 8, simd: 8, relu_simd: 16}
  s4.pos0.net1:   {pe: 2, simd: 2}     #   32 px x 128 x 128 = 524 k
  s4.pos0.net2:   {pe: 2, simd: 2, relu_simd: 16}   # 16 lanes into the global max
  fc1:            {pe: 1, simd: 1}     # 256 x 512 = 131 k
  fc2:            {pe: 1, simd: 1}
  fc3:            {pe: 1, simd: 1}     # 256 x 40 = 10 k

latency: {}
