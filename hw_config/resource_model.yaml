# Resource-model coefficients: every number the resource models (sim/resources/) use, with
# its source or basis. docs/resources.md gives each model's formula. Recalibrate by editing
# this file from your own synthesis/implementation reports (the `calibrate` command fits
# them from Vivado HLS csynth.xml reports, docs/calibrate.md). Every field is required; a misspelt field
# is an error.
#
# Sources: "FINN" = Xilinx/finn src/finn/custom_op/fpgadataflow/ (matrixvectoractivation.py
# bram_estimation, hls/matrixvectoractivation_hls.py lut_estimation and dsp_estimation,
# streamingfifo.py, streamingdatawidthconverter.py), whose MVAU LUT coefficients come from
# the FINN-R paper's experiments (Blott et al., 2018). "UG473/UG474/UG479" = the 7-series
# block RAM / CLB / DSP48E1 user guides. "ours" = a modelling choice of this simulator,
# not fitted to any synthesis result — treat as an order of magnitude until calibrated.
# These defaults describe a 7-series part (the ZC706's XC7Z045).
name: finn-baseline-7series

# Utilisation above this fraction of a device is flagged (timing closure gets hard; FINN's
# platforms.py uses 0.7 LUT / 0.5 FF / 0.8 BRAM and DSP).
safe_fraction: 0.8

memory:
  lutram_depth: 64            # words a LUT column holds: RAM64X1 (UG474); FINN's ceil(depth/64)
  lutram_luts_per_bit: 1.0    # LUTs a bit of width per 64 words (FINN); simple dual-port RAM64M packs 3 bits in 4 LUTs (1.33)
  auto_lutram_max_depth: 128  # ram_style auto: LUTRAM at or below this depth, else BRAM (FINN: embedded weights of <= 128 words go to LUTs)
  mux_lut_per_input: 0.25     # register arrays (ARRAY_PARTITION complete, variable index): UG474 (7-series CLB): a slice's 4 LUT6 with MUXF7/MUXF8 form a 16:1 mux, 0.25 LUT an input a bit (the tree above 16:1 adds ~7%, not counted)
  decode_bits_per_lut: 5      # register arrays: a LUT6 compares 5 index bits with the write enable (UG474 LUT6: 6 inputs)

# A multiplier of a x b bits in LUTs, s = a + b:
#   k_ceil * s * ceil(s / ceil_bits) + k_sum * s + k_prod * a * b + k_const
multiplier:
  k_ceil: 2        # FINN: (2 * ceil((W + A) / 6) - 1) * (W + A) LUTs a multiplier
  ceil_bits: 6     # FINN (a LUT6 takes 6 inputs)
  k_sum: -1        # FINN
  k_prod: 0        # ours: unused (a product term, for fits against synthesis)
  k_const: 0       # ours: unused
  dsp_a_bits: 25   # DSP48E1 multiplier port A (UG479): one DSP a multiply up to 25 x 18
  dsp_b_bits: 18   # DSP48E1 port B; wider operands take ceil(a/25) * ceil(b/18) DSPs

mvau:
  base_lut: 300              # FINN c0: control, once a layer
  base_ff: 250               # ours: loop counters, FSM, handshakes
  lut_scale: 1.1             # FINN c1: on the per-PE datapath
  adder_lut_per_bit: 1.0     # ours: the library adds each of the SIMD products into the accumulator (acc width), 1 LUT a bit on the carry chain (UG474); FINN's tree is (W+A)(2*SIMD-1)
  acc_lut_per_bit: 1.0       # FINN's acc_luts = acc bits, a PE (the bias add)
  output_lut_per_bit: 1.0    # ours: Q_Out rounding and saturation, a PE
  dsp_adder_lut_scale: 1.0   # FINN: res_type dsp removes only the multiplier LUTs
  input_ff_per_bit: 1.0      # ours (FF, least certain): the input word, SIMD lanes
  weight_ff_per_bit: 1.0     # ours: the weight word leaving the memory, PE*SIMD lanes
  product_ff_stages: 1.0     # ours: registered products (LUT multipliers), product width
  dsp_product_ff_stages: 0   # ours: with DSPs the product registers are the DSP's own (MREG/PREG)
  tree_levels_per_stage: 2   # ours, from hw_config/operator_latency.yaml: a 32-bit add is 2.90 ns, so ~3 fit the 8.75 ns budget at 100 MHz and the first stage also holds the LUT multiplier (3.5 ns): a register every 2 tree levels
  acc_ff_per_bit: 1.0        # ours: one accumulator a PE
  output_ff_per_bit: 1.0     # ours: the output word, a PE

split:                       # DuplicateStreams; FINN has no estimator (0)
  base_lut: 30               # ours
  base_ff: 40                # ours
  ff_per_bit: 1.0            # ours: one register of the word

relu:
  base_lut: 40               # ours
  base_ff: 50                # ours
  lut_per_bit: 1.0           # ours: zero mux on the sign + output conversion, a lane
  ff_per_bit: 1.0            # ours: output register, a lane

requant:                     # the simulator's glue after an MVAU (issue 16); FINN has no estimator
  base_lut: 40               # ours: as relu, the loop's control and handshakes
  base_ff: 50                # ours: as relu
  round_lut_per_bit: 1.0     # ours: the rounding adder on the kept bits, a LUT a bit on the carry chain (UG474)
  saturate_lut_per_bit: 1.0  # ours: the select between x and the saturation bound, a LUT an output bit (the range check folded in)
  ff_per_bit: 1.0            # ours: output register, a lane

add:
  base_lut: 40               # ours
  base_ff: 50                # ours
  adder_lut_per_bit: 1.0     # ours: exact adder of max(Wa, Wb) + 1 bits, carry chain (UG474)
  lut_per_bit: 1.0           # ours: output conversion, a lane
  ff_per_bit: 1.0            # ours: output register, a lane

maxpool:
  base_lut: 60               # ours
  base_ff: 60                # ours
  lut_per_bit: 2.0           # ours: comparator (carry chain) + 2:1 mux, a lane
  ff_per_bit: 1.0            # ours: output register, a lane
  buffer_ff_max_depth: 4     # ours: a running-max pixel of up to 4 words in FFs, deeper ones by the auto rule

dwc:
  base_lut: 20               # ours
  base_ff: 20                # ours
  mux_lut_per_bit: 1.0       # FINN's cset_luts: a LUT a bit of each width-changing step
  ff_per_bit: 1.0            # ours: the lcm(in, out)-lane buffer

label_select:
  base_lut: 50               # ours
  base_ff: 50                # ours
  compare_lut_per_bit: 1.0   # ours: a comparator a lane and top entry (carry chain)
  mux_lut_per_bit: 1.0       # ours: a top entry's insert mux (score + label bits)
  ff_per_bit: 1.0            # ours: the top list and the input word

grouper:                     # the library's grouper_urs / grouper_fps as written (docs/resources.md "Grouper"); no FINN counterpart
  base_lut: 600              # ours: the loops' control (read, sample, distance, select, emit), the LFSR and its urem
  base_ff: 700               # ours
  ram_style: auto            # its arrays bound as HLS does by default (storage impl auto: Vivado chooses), by the memory rule above
  index_bits: 16             # the library's ap_uint<16> indices (urs.hpp idx_array, idxs, sampled_idx)
  embedding_bits: 32         # the library's Embedding<D> holds ap_fixed<32,16> (hls4pc.hpp): the stored feature width
  sub_lut_per_bit: 1.0       # ours: 3 subtractors a PE, one LUT a bit on the carry chain (UG474), at the narrowed operand width
  adder_lut_per_bit: 1.0     # ours: 2 adders a PE (x^2 + y^2 + z^2), at the narrowed sum width
  pe_ff_per_bit: 1.0         # ours: each PE operator's output (3 differences, 3 squares, the sum) registered once
  select_lut_per_bit: 2.0    # ours: compare + mux a candidate (distance + index bits)
  select_ff_per_bit: 1.0     # ours: the X candidates and the running minimum
  output_ff_per_bit: 1.0     # ours: the output Embedding<2D>, the center's Embedding<D> and point

fifo:
  auto_srl_max_depth: 2      # Vitis HLS config_storage fifo -impl autosrl (UG1399 2020.2-2025.2): -auto_srl_max_depth default 2: a FIFO of <= 2 words is a shift register
  auto_srl_max_bits: 1024    # UG1399 same page: -auto_srl_max_bits default 1024 (depth x width); larger FIFOs are memories (LUTRAM or BRAM by the memory rule)
  srl_depth: 32              # SRLC32E: 32 words a LUT a bit (UG474)
  ctrl_lut_per_addr_bit: 2   # FINN: address_luts = 2 * ceil(log2 depth)
  ctrl_ff_per_addr_bit: 2    # ours: count / pointers
  output_ff_per_bit: 1.0     # ours: the output register (FINN's Q_srl registers its output)
  base_lut: 4                # ours: full/empty
  base_ff: 4                 # ours

# The uncertainty band: per resource the lowest and highest measured / model ratio the
# evidence shows (docs/resources.md, "Uncertainty"); every total is printed with it and
# `fits` is judged at both ends. Widen or narrow it from your own reports (calibrate prints
# the per-kind ratios).
band:
  lut_low: 0.8       # LUT multiplier cost within ~10% of public Vivado 8x8 results (issue 17's comparison); the other LUT terms are ours: +-20% overall
  lut_high: 1.2
  ff_low: 0.8        # before pipeline registers were counted the model gave 0.4-0.8x the measured FFs (issue 17); with them, taken as 0.8x-2x
  ff_high: 2.0
  bram18_low: 0.9    # structural (RAMB18 tiling, UG473); Vivado may map a small memory to LUTRAM (-10%) or cascade with waste (+10%)
  bram18_high: 1.1
  lutram_low: 0.7    # SRL/LUTRAM packing (RAM64M packs 3 bits in 4 LUTs, UG474) and Vivado's memory choice: +-30%
  lutram_high: 1.3
  dsp_low: 1.0       # structural: DSP48E1 tiles of 25 x 18 (UG479); exact where res_type says dsp
  dsp_high: 1.0

# The shell: a simple-mode AXI DMA, an AXI interconnect/SmartConnect, the accelerator's
# AXI-Lite control, reset glue. Ours, an order of magnitude (Xilinx PG021 tabulates the AXI
# DMA alone per configuration); replace with your block design's utilisation report.
shell:
  lut: 3500
  ff: 5000
  bram18: 6
  lutram: 250
  dsp: 0
