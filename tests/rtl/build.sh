#!/bin/sh
# Build the Verilator harness of relu_dwc_top: tests/rtl/build.sh OUTDIR [BUBBLE] [LATENCY]
# -> OUTDIR/relu_dwc_harness (Verilator's objects in OUTDIR/obj). BUBBLE: 0 (default) or 1;
# LATENCY: the ReLU's register stages, default 2. C++ flags: Verilator's defaults (-Os).
set -eu
[ $# -ge 1 ] && [ $# -le 3 ] || { echo "usage: $0 OUTDIR [BUBBLE] [LATENCY]" >&2; exit 2; }
out=$1
bubble=${2:-0}
latency=${3:-2}
case $bubble in 0|1) ;; *) echo "$0: BUBBLE must be 0 or 1" >&2; exit 2 ;; esac
case $latency in ''|*[!0-9]*|0) echo "$0: LATENCY must be an integer >= 1" >&2; exit 2 ;; esac
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
verilator --cc --exe --build --trace -j 2 -Wall \
  --top-module relu_dwc_top -GBUBBLE="$bubble" -GLATENCY="$latency" \
  -Mdir "$out/obj" -o "$out/relu_dwc_harness" \
  "$here/relu_dwc_top.v" "$here/relu_simd.v" "$here/axis_dwc.v" "$here/relu_dwc_harness.cc"
