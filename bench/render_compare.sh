#!/usr/bin/env bash
# Renderer frames/s of two bench_render binaries (e.g. a main-branch build and this one),
# run alternately on one core, `rounds` times each; prints per benchmark the best frames/s
# of each (other load only slows a run down) and their ratio.
#   bench/render_compare.sh BASE/bench/bench_render build/bench/bench_render [rounds] [filter] [cpu]
# The filter defaults to the issue-12 cases: procedural houses, the 150k- and 1M-triangle
# scenes with cluster culling.
set -euo pipefail
base=${1:?usage: render_compare.sh BASE_BINARY NEW_BINARY [rounds] [filter] [cpu]}
new=${2:?usage: render_compare.sh BASE_BINARY NEW_BINARY [rounds] [filter] [cpu]}
rounds=${3:-3}
filter=${4:-'BM_RenderRobotCamera|BM_RenderDense/triangles:150000/clusters:1|BM_RenderBlock/triangles:1000000/clusters:1'}
cpu=${5:-0}
for bin in "$base" "$new"; do
  [ -x "$bin" ] || { echo "render_compare.sh: $bin: not an executable" >&2; exit 2; }
done
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for ((i = 0; i < rounds; ++i)); do
  for which in base new; do
    bin=$base
    [ "$which" = new ] && bin=$new
    taskset -c "$cpu" "$bin" --benchmark_filter="$filter" --benchmark_min_time=0.5 --benchmark_format=json 2>/dev/null |
      python3 -c '
import json, sys
for b in json.load(sys.stdin)["benchmarks"]:
    print(sys.argv[1], b["name"], b["items_per_second"])' "$which" >>"$out"
  done
done
python3 - "$out" <<'EOF'
import collections, sys
best = collections.defaultdict(float)
for line in open(sys.argv[1]):
    which, name, fps = line.split()
    best[(name, which)] = max(best[(name, which)], float(fps))
print(f"{'benchmark':48s} {'base fps':>9s} {'new fps':>9s} {'ratio':>6s}")
for name in sorted({name for name, _ in best}):
    b, n = best[(name, "base")], best[(name, "new")]
    print(f"{name:48s} {b:9.0f} {n:9.0f} {n / b:6.2f}")
EOF
