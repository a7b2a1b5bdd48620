#!/usr/bin/env bash
# Times `tango dataset make` for the default benchmark (36 houses × 3 episodes = 108
# episodes, as in the paper) and prints a table. Usage: bench/dataset_make.sh [build] [threads...]
set -euo pipefail
build=${1:-build}
shift || true
threads=("$@")
[ ${#threads[@]} -gt 0 ] || threads=(0)
out=$(mktemp -d)/dataset
printf '%-8s %-10s %-10s %-10s\n' threads episodes seconds MiB
for t in "${threads[@]}"; do
  rm -rf "$out"
  start=$(date +%s%N)
  "$build/bin/tango" dataset make --houses 36 --episodes-per-house 3 --seed 0 --threads "$t" -q --out "$out" >/dev/null
  end=$(date +%s%N)
  episodes=$(find "$out" -name episode.json | wc -l)
  mib=$(du -sm "$out" | cut -f1)
  ms=$(( (end - start) / 1000000 ))
  printf '%-8s %-10s %-10s %-10s\n' "$t" "$episodes" "$((ms / 1000)).$(printf '%03d' $((ms % 1000)))" "$mib"
done
rm -rf "$(dirname "$out")"
