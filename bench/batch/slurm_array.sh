#!/bin/bash
# A Monte Carlo batch as a Slurm job array: each array task runs one deterministic shard of the batch
# into its own folder; a dependent job merges them. Submit from the project root:
#
#   jobid=$(sbatch --parsable --array=0-15 bench/batch/slurm_array.sh)
#   sbatch --dependency=afterok:$jobid --wrap "build/release/sim/cli/smartobj merge mc-office/shard-* --out mc-office/all"
#
# Variants and other mc flags go after the script name (sbatch passes them on):
#   sbatch --array=0-15 bench/batch/slurm_array.sh --vary radio.channel.shadowing_sigma_db=2,4,6
# Re-submitting the same array resumes: finished runs are skipped, interrupted ones (a pre-empted or timed-out
# task) left only hidden temporary folders that are cleaned. Single tasks of it need the number of shards,
# which their own array no longer shows: sbatch --array=3,7 --export=ALL,SHARDS=16 bench/batch/slurm_array.sh
# Without Slurm (SLURM_ARRAY_TASK_ID unset) it runs every shard one after another and merges: a local check.
#
# Environment: SMARTOBJ (binary), SCENARIO, RUNS (seeds per variant), OUT (parent folder), SHARDS (number of
# shards; default: the array's size when it is a whole 0-N array, else 16 without Slurm).
#SBATCH --job-name=smartobj-mc
#SBATCH --array=0-15
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=smartobj-mc-%A_%a.out
set -euo pipefail

SMARTOBJ=${SMARTOBJ:-build/release/sim/cli/smartobj}
SCENARIO=${SCENARIO:-scenarios/office.yaml}
RUNS=${RUNS:-200}
OUT=${OUT:-mc-office}
if [[ -z ${SHARDS:-} && -n ${SLURM_ARRAY_TASK_ID:-} ]]; then
  # Only a whole 0-N array tells the batch's size; a resubmitted part of it (--array=3,7) does not.
  if [[ $SLURM_ARRAY_TASK_MIN == 0 && $SLURM_ARRAY_TASK_COUNT == $((SLURM_ARRAY_TASK_MAX + 1)) ]]; then
    SHARDS=$SLURM_ARRAY_TASK_COUNT
  else
    echo "slurm_array.sh: array ${SLURM_ARRAY_TASK_MIN}..${SLURM_ARRAY_TASK_MAX} is not a whole 0-N array: set SHARDS" \
      "(sbatch --export=ALL,SHARDS=16 ...) to the number of shards of the batch" >&2
    exit 1
  fi
fi
SHARDS=${SHARDS:-16}
JOBS=${SLURM_CPUS_PER_TASK:-1}

run_shard() {
  "$SMARTOBJ" mc "$SCENARIO" --runs "$RUNS" --jobs "$JOBS" --shard "$1/$SHARDS" --out "$OUT/shard-$1" "${@:2}"
}

if [[ -n "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  run_shard "$SLURM_ARRAY_TASK_ID" "$@"
else
  for ((i = 0; i < SHARDS; i++)); do run_shard "$i" "$@" >/dev/null; done
  "$SMARTOBJ" merge "$OUT"/shard-* --out "$OUT/all"
fi
