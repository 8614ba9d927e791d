# The starting point `fold` folds hw_config/zc706_fit.yaml from (docs/fold.md, "A ZC706 fit"):
# the default config with the two choices a fitting design needs stated.
#  - schedule: ideal — the spec's section 8 loops (FINN-style MVAUs at II 1). As written, the
#    library's conv MVAUs run at II = ceil(PE*SIMD/2) and FCMac is unpipelined
#    (docs/schedules.md): no folding reaches more than a few samples/s, so there is nothing
#    to fold for; the resource models follow the same choice (docs/resources.md, "MVAU").
#  - fifo.default_depth: 64 — every FIFO sized by the config, not by the estimate's one-frame
#    occupancy (the transfer layers' input FIFOs would hold a frame's grouped features:
#    16k-48k words, ~450 RAMB18). 64 words keeps every FIFO in SRL or LUTRAM (<= 128 words);
#    HLS's own default is 2. The SystemC run at these depths is slower than the estimate,
#    which assumes unbounded FIFOs: 55.3 vs 95.4 samples/s (at 16 words 49.2, at 128 words
#    65.0 but then no folding meets 95 within 80%; docs/fold.md, "A ZC706 fit").
base: zc706_pointmlp_lite.yaml
name: zc706-fit
schedule: ideal
fifo: {default_depth: 64}
