#!/usr/bin/env bash
# Slurm job array for `wheelleg optimize --shard`: task i of an array of N runs shard i+1 of N
# and writes OUT/partial-<i+1>-of-<N>.json. Merge afterwards with scripts/slurm/merge.sh (or
# submit with scripts/slurm/submit.sh, which chains the merge as a dependent job).
#
#   sbatch --array=0-$((N-1)) scripts/slurm/optimize_array.sbatch PROBLEM.json OUT [EXTRA FLAGS...]
#
# EXTRA FLAGS go to `wheelleg optimize` unchanged (e.g. --evaluate, --pareto 9). The shard count
# is the array's size (SLURM_ARRAY_TASK_COUNT; the array must be 0..N-1). Each task uses the
# CPUs Slurm gives it (--cpus-per-task, default 1) as evaluation threads. WHEELLEG names the
# binary (default: wheelleg on PATH).
#SBATCH --job-name=wheelleg-design
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
if (($# < 2)); then echo "usage: sbatch --array=0-(N-1) $0 PROBLEM.json OUT [FLAGS...]" >&2; exit 2; fi
problem=$1 out=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?run as a Slurm job array (sbatch --array=0-N)}"
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0} + 1))
exec "${WHEELLEG:-wheelleg}" optimize "$problem" --shard "$shard/$count" --out "$out" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" "$@"
