#!/usr/bin/env bash
# Merges the shards eval.sbatch wrote into OUT/merged (results.jsonl + report).
#
#   sbatch --dependency=afterok:<array job id> scripts/slurm/merge.sbatch OUT
#
# TANGO names the tango program (default: tango on PATH).
#SBATCH --job-name=tango-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%j.out
set -euo pipefail

if [ $# -ne 1 ]; then
  echo "usage: sbatch --dependency=afterok:<array job id> $0 OUT" >&2
  exit 2
fi
out=$1
exec "${TANGO:-tango}" eval merge "$out"/shard-* --out "$out/merged"
