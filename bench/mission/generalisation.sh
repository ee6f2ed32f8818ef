#!/usr/bin/env bash
# The generalisation benchmark: the whole mission, with default settings, over generated buildings (BUILDINGS
# generator seeds x SEEDS run seeds, in normal and in dim light) and over every hand-written scenario of
# scenarios/ (SEEDS run seeds each); then the per-building table, the failure table and the acceptance figures
# (bench/mission/generalisation_table.py). Batches resume: run it again to finish an interrupted one.
#   bench/mission/generalisation.sh [OUT]     (OUT default runs/generalisation)
# Knobs: BUILDINGS (30), DIM_BUILDINGS (10), SEEDS (2), JOBS (nproc), SMARTOBJ (the program); a subset instead:
# GENERATED and DIM (generator seeds, e.g. 2,5,8; 'none' for no batch) and FAMILY (scenario names, e.g. 'home hall').
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
bin=${SMARTOBJ:-build/release/sim/cli/smartobj}
out=${1:-runs/generalisation}
buildings=${BUILDINGS:-30}
dim_buildings=${DIM_BUILDINGS:-10}
seeds=${SEEDS:-2}
jobs=${JOBS:-$(nproc)}
generated=${GENERATED:-1..$buildings}
dim=${DIM:-}
if [[ -z "$dim" ]]; then ((dim_buildings > 0)) && dim=1001..$((1000 + dim_buildings)) || dim=none; fi
family=${FAMILY:-}

# A batch with a failed run still has its other runs counted; the failure is reported, the script goes on.
batch() { "$bin" mc "$@" || echo "generalisation: a run of 'mc $*' failed (see its logs/)" >&2; }
if [[ "$generated" != none ]]; then
  batch scenarios/generated.yaml --runs "$seeds" --jobs "$jobs" --out "$out/generated" --vary "generator.seed=$generated"
fi
if [[ "$dim" != none ]]; then
  batch scenarios/generated.yaml --runs "$seeds" --jobs "$jobs" --out "$out/generated-dim" \
    --vary "generator.seed=$dim" --vary generator.lighting=dim
fi
for f in scenarios/*.yaml; do
  name=$(basename "$f" .yaml)
  [[ "$name" == generated ]] && continue
  [[ -n "$family" && " $family " != *" $name "* ]] && continue
  batch "$f" --runs "$seeds" --jobs "$jobs" --out "$out/family/$name"
done
python3 bench/mission/generalisation_table.py "$out"
