#!/usr/bin/env bash
# Submits a sharded tango evaluation: an N-task array (eval.sbatch) and the merge job
# (merge.sbatch) that starts when every task has succeeded (--dependency=afterok).
#
#   scripts/slurm/submit.sh N DATASET OUT [tango eval options...]
#
# Prints "array <id>" and "merge <id>". SBATCH_ARGS adds sbatch options to both jobs
# (e.g. SBATCH_ARGS="--partition=gpu --time=04:00:00"); TANGO is passed to the jobs.
set -euo pipefail

if [ $# -lt 3 ] || ! [[ $1 =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 N DATASET OUT [tango eval options...]  (N >= 1 shards)" >&2
  exit 2
fi
n=$1 dataset=$2 out=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out/logs"
# shellcheck disable=SC2086  # SBATCH_ARGS is a list of options
array=$(sbatch --parsable ${SBATCH_ARGS:-} --array="0-$((n - 1))" --output="$out/logs/eval-%A_%a.out" \
  "$here/eval.sbatch" "$dataset" "$out" "$@")
array=${array%%;*}  # "id;cluster" on multi-cluster setups
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_ARGS:-} --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge-%j.out" "$here/merge.sbatch" "$out")
merge=${merge%%;*}
echo "array $array"
echo "merge $merge"
