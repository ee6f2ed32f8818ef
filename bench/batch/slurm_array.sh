#!/bin/bash
# A Monte Carlo batch as a Slurm job array: each array task runs one deterministic shard of the batch
# into its own folder; a dependent job merges them. Submit from the project root:
#
#   jobid=$(sbatch --parsable --array=0-15 bench/batch/slurm_array.sh)
#   sbatch --dependency=afterok:$jobid --wrap "build/release/sim/cli/smartobj merge mc-office/shard-* --out mc-office/all"
#
# Variants and other mc flags go after the script name (sbatch passes them on):
#   sbatch --array=0-15 bench/batch/slurm_array.sh --vary radio.channel.shadowing_sigma_db=2,4,6
# Re-submitting the same array (or single failed tasks, --array=3,7) resumes: finished runs are skipped,
# interrupted ones (a pre-empted or timed-out task) left only hidden temporary folders that are cleaned.
# Without Slurm (SLURM_ARRAY_TASK_ID unset) it runs every shard one after another and merges: a local check.
#
# Environment: SMARTOBJ (binary), SCENARIO, RUNS (seeds per variant), OUT (parent folder), SHARDS (must
# equal the array size; Slurm's SLURM_ARRAY_TASK_COUNT is used when set).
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
SHARDS=${SLURM_ARRAY_TASK_COUNT:-${SHARDS:-16}}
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
