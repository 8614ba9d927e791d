# PointMLP-Lite as the HLS4PC authors deployed it (spec section 9): 512 points, embedding
# 3 -> 32, four stages of URS + kNN grouping, res_expansion 1.0, no skip connections, no
# grouper normalisation, classifier 256 -> 512 -> 256 -> 40. 648.34 M MACs a frame.
# Layer names (used by hw_config folding and by weights files): embed; <stage>.transfer;
# <stage>.pre<b>.net1/.net2; <stage>.pos<b>.net1/.net2; fc1, fc2, fc3. docs/model-config.md.
name: pointmlp-lite
points: 512
classes: 40
sampling: urs            # urs | fps
knn_sort: selection      # selection (the paper's) | insertion
normalization: none      # the hardware grouper passes raw features
skip_connections: false  # the authors removed them; --skip-connections turns them on
res_expansion: 1.0
embedding: 32
stages:
  - {name: s1, groups: 256, neighbours: 16, expansion: 2, pre_blocks: 1, pos_blocks: 1}
  - {name: s2, groups: 128, neighbours: 16, expansion: 2, pre_blocks: 1, pos_blocks: 1}
  - {name: s3, groups: 64, neighbours: 16, expansion: 2, pre_blocks: 2, pos_blocks: 2}
  - {name: s4, groups: 32, neighbours: 16, expansion: 1, pre_blocks: 1, pos_blocks: 1}
classifier: [512, 256]
# The paper's accuracy for this model (spec section 9), printed beside a run's accuracy and
# never an input: trained and tested by the authors on the full ModelNet40.
published: {oa_float: 0.9169, oa_fixed: 0.9153, data: "the HLS4PC paper, full ModelNet40 (9,843 train / 2,468 test objects)"}
