#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/, HLS4PC_FUZZ=ON) and runs each
# (docs/robustness.md), either
#   fuzz/run.sh --ci [TARGET ...]                     a fixed seed and number of executions per
#                                                     target (fuzz/ci_runs.txt): CI's mode, the
#                                                     same inputs every time, so a landing fails
#                                                     only on a real, reproducible finding; or
#   fuzz/run.sh [SECONDS_EACH=60] [TARGET ...]        random seeds for a bounded time: the longer
#                                                     search, run by hand
# (targets: hex_dump format config dataset reports vcd).
# Environment: FUZZ_BUILD_DIR (build-fuzz), FUZZ_JOBS (targets run side by side, 2),
# FUZZ_WORK_DIR (new corpus entries and crash artifacts; default $FUZZ_BUILD_DIR/work).
# Every target first replays its committed seeds (fuzz/corpus/<t>) and regression inputs
# (fuzz/regressions/<t>, crashes found earlier), then fuzzes. Exit status: 0 when every run
# was clean, 1 when any target found a crash (the input is in the work dir's artifacts/<t>/;
# copy it to fuzz/regressions/<t>/ once fixed). Prints the executions per target.
set -euo pipefail
cd "$(dirname "$0")/.."
ci=0
seconds=60
if [ "${1:-}" = --ci ]; then
  ci=1
  shift
elif [ $# -gt 0 ]; then
  seconds=$1
  shift
fi
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "fuzz/run.sh: SECONDS_EACH '$seconds': expected a whole number of seconds or --ci" >&2; exit 2; }
targets=("$@")
((${#targets[@]})) || targets=(hex_dump format config dataset reports vcd)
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
  # 2. fuzzing: new inputs go to the work corpus (emptied above, so a CI run starts from the
  # committed inputs alone); seeds are read, never written
  local budget what norand=()
  if ((ci)); then
    local runs seed
    read -r runs seed < <(awk -v t="$t" '$1 == t {print $2, $3}' fuzz/ci_runs.txt)
    [ -n "${runs:-}" ] || { echo "fuzz/run.sh: fuzz/ci_runs.txt has no line for '$t'" >&2; return 1; }
    budget=(-runs="$runs" -seed="$seed" -reload=0)
    what="seed $seed"
    # A fixed seed alone is not enough: ASan's heap addresses move with ASLR and steer some
    # paths (hash orders, alignment), and libFuzzer re-reads its output corpus every second
    # (-reload), so the same seed found different inputs run to run. Without ASLR and
    # without reloading, two runs are identical (same coverage, corpus and final stats).
    if setarch "$(uname -m)" -R true 2>/dev/null; then
      norand=(setarch "$(uname -m)" -R)
    else
      echo "fuzz $t: setarch -R is not permitted here: the run may differ from CI's" >&2
    fi
  else
    budget=(-max_total_time="$seconds")
    what="${seconds} s"
  fi
  local rc=0 start=$SECONDS
  "${norand[@]}" "$bin" "$work/corpus/$t" "fuzz/corpus/$t" "${regress[@]}" "${dict[@]}" "${budget[@]}" -timeout=20 \
    -rss_limit_mb=3072 -max_len=65536 -print_final_stats=1 -artifact_prefix="$work/artifacts/$t/" >"$log" 2>&1 || rc=$?
  local execs
  execs=$(awk '/stat::number_of_executed_units/{print $NF}' "$log" | tail -1)
  echo "fuzz $t: ${execs:-0} executions ($what, $((SECONDS - start)) s), exit $rc, $(ls "$work/artifacts/$t" | wc -l) artifact(s)"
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
