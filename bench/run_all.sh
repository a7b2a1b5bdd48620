#!/usr/bin/env bash
# Runs every Google Benchmark program (median of 5 repetitions, one thread each).
set -euo pipefail
build=${1:-build}
for b in "$build"/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  taskset -c 0 "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_display_aggregates_only=true 2>&1 | grep -E 'median|^Benchmark|^-' || true
done
