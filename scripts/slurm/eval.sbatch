#!/usr/bin/env bash
# One shard of a tango evaluation per task of a Slurm job array.
#
#   sbatch --array=0-<N-1> scripts/slurm/eval.sbatch DATASET OUT [tango eval options...]
#
# Task I of N runs `tango eval --shard I/N` into OUT/shard-I with SLURM_CPUS_PER_TASK
# threads. A requeued or resubmitted task resumes its shard (finished runs are kept).
# scripts/slurm/submit.sh submits the array and the merge job that runs after it.
# TANGO names the tango program (default: tango on PATH).
#SBATCH --job-name=tango-eval
#SBATCH --cpus-per-task=4
#SBATCH --requeue
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=0-<N-1> $0 DATASET OUT [tango eval options...]" >&2
  exit 2
fi
dataset=$1 out=$2
shift 2
# Shards are numbered 0..N-1. N is SHARDS when set (to rerun some tasks of an array:
# SHARDS=8 sbatch --array=3,5 ...), else the array's size, which must then be 0-<N-1>
# (a %limit is fine, a step is not).
if [ -n "${SHARDS:-}" ]; then
  count=$SHARDS
elif [ "${SLURM_ARRAY_TASK_MIN}" -eq 0 ] && [ "${SLURM_ARRAY_TASK_COUNT}" -eq $((SLURM_ARRAY_TASK_MAX + 1)) ]; then
  count=$SLURM_ARRAY_TASK_COUNT
else
  echo "eval.sbatch: --array must be 0-<N-1> (got ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX}," \
    "${SLURM_ARRAY_TASK_COUNT} tasks), or set SHARDS=N to run some of N shards" >&2
  exit 2
fi
shard="${SLURM_ARRAY_TASK_ID}/${count}"
echo "eval.sbatch: shard ${shard} on $(hostname) with ${SLURM_CPUS_PER_TASK:-1} threads"
exec "${TANGO:-tango}" eval --dataset "$dataset" --out "$out/shard-${SLURM_ARRAY_TASK_ID}" --shard "$shard" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@"
