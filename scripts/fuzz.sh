#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ (preset fuzz: clang, ASan + UBSan) and runs each one for
# SECONDS (default 20) from its seed corpus fuzz/corpus/<harness>/ plus what earlier runs found
# (build/fuzz/runs/<harness>/corpus). Fails on any crash, sanitizer report, leak, hang (-timeout) or
# out-of-memory (-rss_limit_mb); the input that did it is kept as build/fuzz/runs/<harness>/crash-*
# (re-run it: build/fuzz/fuzz/<harness> FILE). Prints executions, exec/s and coverage per harness.
# Usage: scripts/fuzz.sh [SECONDS] [HARNESS ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
[ $# -gt 0 ] && shift
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(fuzz_case fuzz_msh fuzz_csv fuzz_factors fuzz_surrogate)
jobs="${BFSI_JOBS:-$(nproc)}"

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
echo "== fuzz build (clang, libFuzzer, ASan + UBSan)"
cmake --preset fuzz "${launcher[@]}" >/dev/null
cmake --build --preset fuzz -j "$jobs"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
runs=build/fuzz/runs
failed=()
summary="| harness | executions | exec/s | coverage (edges) | features | corpus | peak RSS (MB) | result |"$'\n'"|---|---|---|---|---|---|---|---|"
for harness in "${harnesses[@]}"; do
  echo "== $harness: ${seconds} s"
  mkdir -p "$runs/$harness/corpus"
  log="$runs/$harness/log.txt"
  result=ok
  if ! "build/fuzz/fuzz/$harness" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -detect_leaks=1 \
      -print_final_stats=1 -artifact_prefix="$runs/$harness/" "$runs/$harness/corpus" "fuzz/corpus/$harness" \
      >"$log" 2>&1; then
    result=FAILED
    failed+=("$harness")
    grep -E "ERROR|SUMMARY|Test unit written|==[0-9]+==|runtime error" "$log" | head -20 || true
  fi
  stat() { grep -oE "^stat::$1: *[0-9]+" "$log" | grep -oE "[0-9]+$" || echo "?"; }
  last=$(grep -E "^#[0-9]+" "$log" | tail -1)
  cov=$(grep -oE "cov: [0-9]+" <<<"$last" | grep -oE "[0-9]+" || echo "?")
  ft=$(grep -oE "ft: [0-9]+" <<<"$last" | grep -oE "[0-9]+" || echo "?")
  corp=$(grep -oE "corp: [0-9]+" <<<"$last" | grep -oE "[0-9]+" || echo "?")
  summary+=$'\n'"| $harness | $(stat number_of_executed_units) | $(stat average_exec_per_sec) | $cov | $ft | $corp | $(stat peak_rss_mb) | $result |"
done
echo "$summary"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (logs and inputs in $runs/)"
  exit 1
fi
echo "fuzz: no crash, leak, hang or out-of-memory in ${#harnesses[@]} harnesses"
