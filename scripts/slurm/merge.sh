#!/usr/bin/env bash
# The merge step of a sharded design run: combines OUT/partial-*.json into MERGED (the files an
# unsharded `wheelleg optimize --out MERGED` writes). Runs as a Slurm job (submit.sh chains it
# after the array with --dependency=afterok) or by hand.
#   scripts/slurm/merge.sh OUT MERGED
#SBATCH --job-name=wheelleg-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-merge-%j.out
set -euo pipefail
if (($# != 2)); then echo "usage: $0 OUT MERGED" >&2; exit 2; fi
exec "${WHEELLEG:-wheelleg}" merge "$1" --out "$2" --threads "${SLURM_CPUS_PER_TASK:-1}"
