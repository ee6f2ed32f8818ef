#!/usr/bin/env bash
# The generalisation benchmark: the whole mission, with default settings, over generated buildings (BUILDINGS
# generator seeds x SEEDS run seeds, in normal and in dim light) and over every hand-written scenario of
# scenarios/ (SEEDS run seeds each); then the per-building table, the failure table and the acceptance figures
# (bench/mission/generalisation_table.py). Batches resume: run it again to finish an interrupted one.
#   bench/mission/generalisation.sh [OUT]     (OUT default runs/generalisation)
# Knobs: BUILDINGS (30), DIM_BUILDINGS (10), SEEDS (2), JOBS (nproc), SMARTOBJ (the program).
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
bin=${SMARTOBJ:-build/release/sim/cli/smartobj}
out=${1:-runs/generalisation}
buildings=${BUILDINGS:-30}
dim_buildings=${DIM_BUILDINGS:-10}
seeds=${SEEDS:-2}
jobs=${JOBS:-$(nproc)}

# A batch with a failed run still has its other runs counted; the failure is reported, the script goes on.
batch() { "$bin" mc "$@" || echo "generalisation: a run of 'mc $*' failed (see its logs/)" >&2; }
batch scenarios/generated.yaml --runs "$seeds" --jobs "$jobs" --out "$out/generated" --vary "generator.seed=1..$buildings"
if ((dim_buildings > 0)); then
  batch scenarios/generated.yaml --runs "$seeds" --jobs "$jobs" --out "$out/generated-dim" \
    --vary "generator.seed=1001..$((1000 + dim_buildings))" --vary generator.lighting=dim
fi
for f in scenarios/*.yaml; do
  name=$(basename "$f" .yaml)
  [[ "$name" == generated ]] && continue
  batch "$f" --runs "$seeds" --jobs "$jobs" --out "$out/family/$name"
done
python3 bench/mission/generalisation_table.py "$out"
