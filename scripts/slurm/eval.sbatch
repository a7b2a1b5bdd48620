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
# Shards are numbered 0..N-1: the array must be 0-<N-1> (a %limit is fine, a step is not).
if [ "${SLURM_ARRAY_TASK_MIN}" -ne 0 ] || [ "${SLURM_ARRAY_TASK_COUNT}" -ne $((SLURM_ARRAY_TASK_MAX + 1)) ]; then
  echo "eval.sbatch: --array must be 0-<N-1>, got ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX}" \
    "(${SLURM_ARRAY_TASK_COUNT} tasks)" >&2
  exit 2
fi
shard="${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}"
echo "eval.sbatch: shard ${shard} on $(hostname) with ${SLURM_CPUS_PER_TASK:-1} threads"
exec "${TANGO:-tango}" eval --dataset "$dataset" --out "$out/shard-${SLURM_ARRAY_TASK_ID}" --shard "$shard" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@"
