# PointMLP-Elite, the authors' float baseline (spec section 11): 1024 points, FPS from
# index 0, k = 24, res_expansion 0.25, skip connections in every block, 'anchor'
# normalisation. The hardware grouper does not normalise, so the pipeline refuses this
# file as it is (normalization: anchor exists for the float reference); with
# normalization: none it builds, as a what-if.
name: pointmlp-elite
points: 1024
classes: 40
sampling: fps
fps_start: 0
knn_sort: selection
normalization: anchor
skip_connections: true
res_expansion: 0.25
embedding: 32
stages:
  - {name: s1, groups: 512, neighbours: 24, expansion: 2, pre_blocks: 1, pos_blocks: 1}
  - {name: s2, groups: 256, neighbours: 24, expansion: 2, pre_blocks: 1, pos_blocks: 1}
  - {name: s3, groups: 128, neighbours: 24, expansion: 2, pre_blocks: 2, pos_blocks: 2}
  - {name: s4, groups: 64, neighbours: 24, expansion: 1, pre_blocks: 1, pos_blocks: 1}
classifier: [512, 256]
# The float accuracy the HLS4PC paper cites for this baseline (spec section 9), printed beside
# a run's accuracy and never an input.
published: {oa_float: 0.936, data: "PointMLP-Elite as the HLS4PC paper cites it, full ModelNet40 (9,843 train / 2,468 test objects)"}
