#!/usr/bin/env bash
# Submits a sharded design run: an N-task array, then the merge as a job that starts when every
# array task has succeeded. Prints the two job ids.
#   scripts/slurm/submit.sh N PROBLEM.json OUT MERGED [FLAGS for optimize...]
set -euo pipefail
if (($# < 4)); then echo "usage: $0 N PROBLEM.json OUT MERGED [FLAGS...]" >&2; exit 2; fi
n=$1 problem=$2 out=$3 merged=$4
shift 4
here=$(cd "$(dirname "$0")" && pwd)
array=$(sbatch --parsable --array=0-$((n - 1)) "$here/optimize_array.sbatch" "$problem" "$out" "$@")
merge=$(sbatch --parsable --dependency=afterok:"$array" "$here/merge.sh" "$out" "$merged")
echo "$array $merge"
