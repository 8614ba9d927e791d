# A PointMLP-Lite folding that fits the ZC706 within 80% of every resource by the model
# (docs/fold.md, "A ZC706 fit"; README). Regenerate, after a model change, with
#   hls4pc-sim fold --hw hw_config/zc706_fit_base.yaml \
#     --weights data/procedural40/pointmlp_lite_w8a8.h5 --target-sps 95 --allow-dsp \
#     --out hw_config/zc706_fit.yaml
# and put this header back; tests/dse/zc706_fit_test.cpp fails when the file and that
# command's output differ, or when the file no longer fits.
# Figures (2026-12-18, the bundled weights retrained; estimates, docs/resources.md for the band):
#   estimate --hw hw_config/zc706_fit.yaml: 95.4 samples/s (ideal schedule, unbounded FIFOs);
#     169,688 LUT (77.6%), 124,806 FF, 800 BRAM18 (400 BRAM36), 18,866 LUTRAM, 509 DSP
#   run --hw hw_config/zc706_fit.yaml (the bundled weights: 28 requant stages more):
#     174,864 LUT (80.0%), 130,430 FF, 800 BRAM18, 21,138 LUTRAM, 509 DSP;
#     SystemC at the 64-word FIFOs: 55.3 samples/s (1,808,696 cycles a frame)
# Folded by `hls4pc-sim fold --target-sps 95.0` for zc706 at 80% utilisation (docs/fold.md).
# Target met: 95.4 samples/s, 1048584 cycles a frame (bottleneck s1.transfer).
# Estimated: 174,864 LUT, 130,430 FF, 800 BRAM18, 21,138 LUTRAM, 509 DSP (resource model finn-baseline-7series).
base: "zc706_fit_base.yaml"
name: zc706-fit-fold
device: xc7z045
schedule: ideal
hls_tool: vivado-hls-2019.2
knn: {pes: 3}
layers:
  embed:           {pe: 1, simd: 1, relu_simd: 0, res_type: dsp, ram_style: auto}  # 49160 cycles, relu/pool 16386
  s1.transfer:     {pe: 2, simd: 8, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 131074
  s1.pre0.net1:    {pe: 2, simd: 8, relu_simd: 0, res_type: lut, ram_style: auto}  # 1048584 cycles, relu/pool 131074
  s1.pre0.net2:    {pe: 2, simd: 8, relu_simd: 4, res_type: lut, ram_style: auto}  # 1048584 cycles, relu/pool 1048579
  s1.pos0.net1:    {pe: 1, simd: 1, relu_simd: 0, res_type: lut, ram_style: auto}  # 1048584 cycles, relu/pool 16386
  s1.pos0.net2:    {pe: 1, simd: 1, relu_simd: 0, res_type: lut, ram_style: auto}  # 1048584 cycles, relu/pool 16386
  s2.transfer:     {pe: 2, simd: 16, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 131074
  s2.pre0.net1:    {pe: 4, simd: 8, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 65538
  s2.pre0.net2:    {pe: 4, simd: 8, relu_simd: 8, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 524291
  s2.pos0.net1:    {pe: 1, simd: 2, relu_simd: 0, res_type: lut, ram_style: auto}  # 1048584 cycles, relu/pool 16386
  s2.pos0.net2:    {pe: 1, simd: 2, relu_simd: 0, res_type: lut, ram_style: auto}  # 1048584 cycles, relu/pool 16386
  s3.transfer:     {pe: 4, simd: 16, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 65538
  s3.pre0.net1:    {pe: 4, simd: 16, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 65538
  s3.pre0.net2:    {pe: 4, simd: 16, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 65538
  s3.pre1.net1:    {pe: 4, simd: 16, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 65538
  s3.pre1.net2:    {pe: 4, simd: 16, relu_simd: 8, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 1048579
  s3.pos0.net1:    {pe: 1, simd: 4, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 16386
  s3.pos0.net2:    {pe: 1, simd: 4, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 16386
  s3.pos1.net1:    {pe: 1, simd: 4, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 16386
  s3.pos1.net2:    {pe: 1, simd: 4, relu_simd: 0, res_type: lut, ram_style: auto}  # 1048584 cycles, relu/pool 16386
  s4.transfer:     {pe: 4, simd: 16, relu_simd: 0, res_type: dsp, ram_style: auto}  # 1048584 cycles, relu/pool 32770
  s4.pre0.net1:    {pe: 2, simd: 16, relu_simd: 0, res_type: lut, ram_style: block}  # 1048584 cycles, relu/pool 65538
  s4.pre0.net2:    {pe: 2, simd: 16, relu_simd: 8, res_type: lut, ram_style: block}  # 1048584 cycles, relu/pool 524291
  s4.pos0.net1:    {pe: 1, simd: 2, relu_simd: 0, res_type: lut, ram_style: auto}  # 1048584 cycles, relu/pool 8194
  s4.pos0.net2:    {pe: 2, simd: 1, relu_simd: 0, res_type: lut, ram_style: block}  # 1048584 cycles, relu/pool 524291
  fc1:             {pe: 1, simd: 2, relu_simd: 0, res_type: lut, ram_style: auto}  # 65544 cycles, relu/pool 514
  fc2:             {pe: 1, simd: 1, relu_simd: 0, res_type: lut, ram_style: auto}  # 131080 cycles, relu/pool 258
  fc3:             {pe: 1, simd: 1, relu_simd: 0, res_type: lut, ram_style: auto}  # 10248 cycles
