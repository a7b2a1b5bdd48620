#!/usr/bin/env bash
# Integration test of the Slurm scripts on a real single-node cluster started here:
# munged, slurmctld and slurmd (Debian's slurm-wlm and munge) with a localhost-only
# slurm.conf and a fresh munge key in a temporary folder. It submits a 2-task array
# (scripts/slurm/submit.sh → eval.sbatch) and the afterok merge job on a tiny generated
# dataset, waits (bounded), and compares the merged results with a single-process run.
# The daemons are always stopped and the folder removed (trap), also on failure.
#
#   tests/cluster/slurm_test.sh [path/to/tango]
#
# Needs root (the daemons run as root here). Not root: prints why and exits 77 (CTest's
# skip code). Root without the packages: fails, naming scripts/install-deps.sh.
set -euo pipefail

repo=$(cd "$(dirname "$0")/../.." && pwd)
tango=$(realpath "${1:-$repo/build/bin/tango}")
timeout_s=${SLURM_TEST_TIMEOUT_S:-300}
start=$(date +%s)

if [ "$(id -u)" -ne 0 ]; then
  echo "slurm_test: SKIPPED: needs root to start munged, slurmctld and slurmd (CI runs as root)"
  exit 77
fi
for p in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$p" > /dev/null || { echo "slurm_test: FAIL: '$p' not found: run scripts/install-deps.sh" >&2; exit 1; }
done
[ -x "$tango" ] || { echo "slurm_test: FAIL: no tango program at '$tango'" >&2; exit 1; }

tmp=$(mktemp -d /tmp/tango-slurm-test.XXXXXX)
pids=()
cleanup() {
  local rc=$?
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  if [ $rc -ne 0 ] && [ -d "$tmp" ]; then
    for f in "$tmp"/log/*.log "$tmp"/out/logs/*.out; do
      [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }
    done
  fi
  rm -rf "$tmp"
  exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM

mkdir -p "$tmp"/{munge,log,state,spool}
chmod 700 "$tmp/munge"
# A fresh 1 KiB key: this cluster trusts only itself.
head -c 1024 /dev/urandom > "$tmp/munge/munge.key"
chmod 400 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/log/munged.log" --seed-file="$tmp/munge/seed"
for _ in $(seq 50); do [ -s "$tmp/munge/munged.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$tmp/munge/munged.pid")")

# Ports from the process id, so that two test runs on one machine do not collide.
ctld_port=$((20000 + ($$ % 10000) * 2))
host=$(hostname -s)
cpus=$(nproc)
cat > "$tmp/slurm.conf" << CONF
ClusterName=tangotest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
MpiDefault=none
SwitchType=switch/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -i
for _ in $(seq 50); do [ -s "$tmp/slurmctld.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$tmp/slurmctld.pid")")
slurmd
for _ in $(seq 50); do [ -s "$tmp/slurmd.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$tmp/slurmd.pid")")
for _ in $(seq 100); do
  sinfo -h -o %t 2> /dev/null | grep -qE '^(idle|mix|alloc)' && break
  sleep 0.2
done
sinfo -h -o "%P %D %t %c" | sed 's/^/slurm_test: partition /'

# Tiny work: 2 houses x 1 episode, one controller, gt-metric, 40 steps (4 runs).
opts=(--controllers robohop,tango --goal-source gt-metric --difficulty easy --max-steps 40 --no-pictures)
"$tango" dataset make --out "$tmp/dataset" --houses 2 --episodes-per-house 1 --seed 3 --threads 1 --quiet > /dev/null
"$tango" eval --dataset "$tmp/dataset" --out "$tmp/single" "${opts[@]}" --threads 1 --quiet > /dev/null

ids=$(SBATCH_ARGS="--cpus-per-task=1" TANGO="$tango" "$repo/scripts/slurm/submit.sh" 2 "$tmp/dataset" "$tmp/out" \
  "${opts[@]}")
echo "$ids" | sed 's/^/slurm_test: submitted /'
array=$(echo "$ids" | awk '$1 == "array" {print $2}')
merge=$(echo "$ids" | awk '$1 == "merge" {print $2}')

deadline=$((start + timeout_s))
while squeue -h -j "$array,$merge" 2> /dev/null | grep -q .; do
  if [ "$(date +%s)" -gt "$deadline" ]; then
    echo "slurm_test: FAIL: jobs still queued or running after ${timeout_s} s:" >&2
    squeue >&2 || true
    scancel "$array" "$merge" 2> /dev/null || true
    exit 1
  fi
  sleep 1
done
for job in "${array}_0" "${array}_1" "$merge"; do
  state=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | head -1)
  echo "slurm_test: job $job $state"
  [ "$state" = "JobState=COMPLETED" ] || { echo "slurm_test: FAIL: job $job did not complete" >&2; exit 1; }
done

# Merged = single process, run for run (the wall time is the only field that may differ).
python3 - "$tmp/single/results.jsonl" "$tmp/out/merged/results.jsonl" "$tmp/out" << 'PY'
import json, pathlib, sys
def runs(path):
    lines = [json.loads(l) for l in pathlib.Path(path).read_text().splitlines() if l]
    for r in lines:
        r.pop("wall_time_s")
    return sorted(json.dumps(r, sort_keys=True) for r in lines)
single, merged = runs(sys.argv[1]), runs(sys.argv[2])
shards = [len(runs(p)) for p in sorted(pathlib.Path(sys.argv[3]).glob("shard-*/results.jsonl"))]
print(f"slurm_test: shards hold {shards} runs; merged {len(merged)}, single process {len(single)}")
if single != merged or len(single) == 0:
    sys.exit("slurm_test: FAIL: merged results differ from the single-process run")
print("slurm_test: merged results == single-process results, run for run")
PY
[ -s "$tmp/out/merged/summary.md" ] || { echo "slurm_test: FAIL: no merged summary.md" >&2; exit 1; }
echo "slurm_test: PASS in $(($(date +%s) - start)) s"
