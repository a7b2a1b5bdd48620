#!/usr/bin/env bash
# Runs every libFuzzer harness of BUILD (a TANGO_BUILD_FUZZERS build) for SECONDS each,
# one after another, from the seed corpora (fuzz_seeds) plus what earlier runs kept in
# BUILD/fuzz/<harness>/corpus, and prints one line per harness: seconds, executions,
# corpus files, and the findings of the fuzzing process (crashes, timeouts, leaks,
# out-of-memory; their inputs are in BUILD/fuzz/<harness>/artifacts). Exits non-zero if
# any harness found anything.
#
# The mesh harness imports through the parser child process: assimp aborting or
# crashing there, or the child reaching its memory limit, is the isolation working (the
# harness gets a tango::Error). Such reports of child processes are counted apart
# ("child" column) and are not findings.
# Usage: run_fuzzers.sh BUILD SECONDS [HARNESS...]
set -uo pipefail
build=$(cd "$1" && pwd)
seconds=$2
shift 2
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(npy image map episode config hm3d_semantic segments_text mesh episode_import)

work="$build/fuzz"
mkdir -p "$work"
"$build/bin/fuzz_seeds" "$work/seeds" "$source_dir" >/dev/null || { echo "fuzz_seeds failed" >&2; exit 1; }

# halt_on_error: the first report ends the run. allocator_may_return_null: an allocation
# over the mesh parser child's memory limit fails in the child instead of aborting it.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:allocator_may_return_null=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}"

limit=$((seconds * 3 + 300))
status=0
printf '%-14s %8s %10s %8s %8s %9s %6s %5s %6s\n' harness seconds execs corpus crashes timeouts leaks oom child
for h in "${harnesses[@]}"; do
  dir="$work/$h"
  mkdir -p "$dir/corpus" "$dir/artifacts"
  log="$dir/last_run.log"
  rm -f "$dir"/artifacts/*
  "$build/bin/${h}_fuzz" "$dir/corpus" "$work/seeds/$h" -max_total_time="$seconds" -timeout=25 \
    -rss_limit_mb=3072 -max_len=65536 -print_final_stats=1 -close_fd_mask=1 \
    -artifact_prefix="$dir/artifacts/" >"$log" 2>&1 &
  pid=$!
  # libFuzzer checks -max_total_time between inputs and runs the whole seed corpus first:
  # a harness stuck past that (a hang its own -timeout missed) is killed and reported
  # instead of holding up the rest.
  (
    trap 'kill $nap 2>/dev/null; exit 0' TERM
    sleep "$limit" &
    nap=$!
    wait $nap && kill -9 $pid
  ) >/dev/null 2>&1 &
  watchdog=$!
  wait $pid
  rc=$?
  kill $watchdog 2>/dev/null
  wait $watchdog 2>/dev/null
  [ $rc -eq 137 ] && echo "  $h: killed after $limit s (stuck; see $log)" >&2
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  secs=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | tail -1 | awk '{print $5}')
  corpus=$(find "$dir/corpus" -type f | wc -l)
  count() { find "$dir/artifacts" -name "$1-*" | wc -l; }
  crashes=$(count crash)
  timeouts=$(count timeout)
  leaks=$(count leak)
  oom=$(count oom)
  child=$(grep -E '^==[0-9]+==' "$log" | grep -E 'ERROR' | grep -vc "^==$pid==")
  printf '%-14s %8s %10s %8s %8s %9s %6s %5s %6s\n' "$h" "${secs:-?}" "${execs:-?}" "$corpus" "$crashes" \
    "$timeouts" "$leaks" "$oom" "$child"
  if [ $rc -ne 0 ] || [ "$crashes$timeouts$leaks$oom" != "0000" ]; then
    status=1
    echo "  $h: exit $rc, see $log and $dir/artifacts/" >&2
  fi
done
exit $status
