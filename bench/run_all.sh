#!/usr/bin/env bash
# Runs every Google Benchmark program (median of 5 repetitions, one thread each).
set -euo pipefail
build=${1:-build}
for b in "$build"/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  if [ "$(basename "$b")" = bench_scan_import ]; then  # one timed import, a table of its own
    taskset -c 0 "$b"
    continue
  fi
  taskset -c 0 "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_display_aggregates_only=true 2>&1 | grep -E 'median|^Benchmark|^-' || true
done
