# Default loop timing of each stage kind (spec section 8): ii = initiation interval of the
# stage's pipelined loop (cycles between iterations; "fold" = the stage's words a pixel),
# depth = pipeline depth in cycles, paid once a frame. These are modelling defaults, not
# synthesis results: override them per kind or per stage in a hardware config's
# `latency:` section with the numbers of an HLS synthesis report.
split: {ii: 1, depth: 1}
mvau: {ii: 1, depth: 8}          # read, multiply, adder tree over SIMD, accumulate, write
relu: {ii: 1, depth: 2}
requant: {ii: 1, depth: 2}      # ours, as relu: one PIPELINE II=1 loop (round, saturate, register)
maxpool: {ii: fold, depth: 3}    # the library's MaxPool1D: II = SF (flagged in reports)
add: {ii: 1, depth: 2}
dwc: {ii: 1, depth: 1}
grouper: {ii: 1, depth: 4}
label_select: {ii: 1, depth: 2}
