#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/, HLS4PC_FUZZ=ON) and runs each for a
# bounded time (docs/robustness.md):
#   fuzz/run.sh [SECONDS_EACH=60] [TARGET ...]        (targets: hex_dump format config dataset)
# Environment: FUZZ_BUILD_DIR (build-fuzz), FUZZ_JOBS (targets run side by side, 2),
# FUZZ_WORK_DIR (new corpus entries and crash artifacts; default $FUZZ_BUILD_DIR/work).
# Every target first replays its committed seeds (fuzz/corpus/<t>) and regression inputs
# (fuzz/regressions/<t>, crashes found earlier), then fuzzes. Exit status: 0 when every run
# was clean, 1 when any target found a crash (the input is in the work dir's artifacts/<t>/;
# copy it to fuzz/regressions/<t>/ once fixed). Prints the executions per target.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(hex_dump format config dataset)
build=${FUZZ_BUILD_DIR:-build-fuzz}
jobs=${FUZZ_JOBS:-2}
work=${FUZZ_WORK_DIR:-$build/work}

if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DHLS4PC_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >&2
fi
cmake --build "$build" -j2 >&2

# LeakSanitizer stays on: libFuzzer reports an input that leaks as a finding.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

run_target() {
  local t=$1 bin="$build/fuzz/fuzz_$t" log="$work/$t.log"
  rm -rf "$work/corpus/$t"
  mkdir -p "$work/corpus/$t" "$work/artifacts/$t"
  local dict=()
  [ -f "fuzz/$t.dict" ] && dict=(-dict="fuzz/$t.dict")
  local regress=()
  [ -d "fuzz/regressions/$t" ] && regress=("fuzz/regressions/$t")
  # 1. the committed inputs, once each (libFuzzer runs files given as arguments once)
  local inputs=()
  while IFS= read -r -d '' f; do inputs+=("$f"); done < <(find "fuzz/corpus/$t" "${regress[@]}" -type f -print0 2>/dev/null)
  if ! "$bin" "${inputs[@]}" >"$work/$t.replay.log" 2>&1; then
    echo "fuzz $t: a committed input fails (see $work/$t.replay.log)" >&2
    return 1
  fi
  # 2. fuzzing: new inputs go to the work corpus; seeds are read, never written
  local rc=0
  "$bin" "$work/corpus/$t" "fuzz/corpus/$t" "${regress[@]}" "${dict[@]}" -max_total_time="$seconds" -timeout=20 \
    -rss_limit_mb=3072 -max_len=65536 -print_final_stats=1 -artifact_prefix="$work/artifacts/$t/" >"$log" 2>&1 || rc=$?
  local execs
  execs=$(awk '/stat::number_of_executed_units/{print $NF}' "$log" | tail -1)
  echo "fuzz $t: ${execs:-0} executions in ${seconds} s, exit $rc, $(ls "$work/artifacts/$t" | wc -l) artifact(s)"
  if [ "$rc" -ne 0 ]; then
    grep -E "FUZZ FINDING|ERROR: |SUMMARY: |runtime error" "$log" | head -5 >&2 || true
    return 1
  fi
}

mkdir -p "$work"
for t in "${targets[@]}"; do
  [ -x "$build/fuzz/fuzz_$t" ] || { echo "fuzz/run.sh: no target '$t'" >&2; exit 2; }
  rm -f "$work/$t.status"
  ( if run_target "$t"; then echo ok >"$work/$t.status"; else echo failed >"$work/$t.status"; fi ) &
  while (($(jobs -rp | wc -l) >= jobs)); do sleep 1; done
done
wait
failed=0
for t in "${targets[@]}"; do
  [ "$(cat "$work/$t.status" 2>/dev/null)" = ok ] || { failed=1; echo "fuzz $t: FAILED" >&2; }
done
exit $failed
