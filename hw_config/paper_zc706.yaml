# The paper's configuration (spec section 9): everything the HLS4PC paper states about its
# ZC706 implementation, on top of the default config, which already follows it. The
# `expect_model` facts make the builder refuse a model that differs from the paper's
# (512 points, k = 16, 256/128/64/32 groups). docs/paper-comparison.md sets the
# simulator's figures for this preset beside the published 990 samples/s and 648 GOPS.
base: zc706_pointmlp_lite.yaml
name: paper-zc706
device: xc7z045
clock_mhz: 100                                       # paper: 100 MHz
formats:
  activation: ap_fixed<8,3,AP_RND_ZERO,AP_WRAP>      # paper: 8-bit activations
  weight: ap_fixed<8,1,AP_RND_ZERO,AP_WRAP>          # paper: 8-bit weights
knn: {pes: 4}                                        # paper: X = 4 distance PEs
expect_model: {points: 512, neighbours: 16, groups: [256, 128, 64, 32]}
# The paper's results (spec section 9), printed beside the simulator's figures — compared
# against, never tuned into the models. BRAM as the paper counts it: 73% of the ZC706's 545
# RAMB36, so 401 is in BRAM36 units.
published: {lut: 92000, ff: 34000, bram36: 401, dsp: 0, samples_per_second: 990, gops: 648}
