#!/usr/bin/env bash
# The fault benchmark: the office mission with each fault of scenarios/faults/ (and the office without one, the
# baseline) over SEEDS run seeds, one run at a time, each under a time limit so a hang is caught as one; then the
# table of bench/faults/README.md (bench/faults/faults_table.py). Runs already finished are kept: run it again
# to finish an interrupted batch.
#   bench/faults/run.sh [OUT]     (OUT default runs/faults)
# Knobs: SEEDS (3), SCENARIOS (scenarios/office.yaml scenarios/faults/*.yaml), LIMIT_S (900, wall time of a
# run), SMARTOBJ (the program).
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
bin=${SMARTOBJ:-build/release/sim/cli/smartobj}
out=${1:-runs/faults}
seeds=${SEEDS:-3}
limit=${LIMIT_S:-900}
read -r -a scenarios <<< "${SCENARIOS:-scenarios/office.yaml $(ls scenarios/faults/*.yaml | tr '\n' ' ')}"
mkdir -p "$out"
status="$out/status.csv"
[[ -f "$status" ]] || echo "scenario,file,seed,exit_code,wall_s" > "$status"
for f in "${scenarios[@]}"; do
  name=$(basename "$f" .yaml)
  for ((seed = 1; seed <= seeds; ++seed)); do
    dir="$out/$name-seed$seed"
    [[ -f "$dir/metrics.json" ]] && continue
    rm -rf "$dir"
    start=$(date +%s.%N)
    timeout "$limit" "$bin" run "$f" --seed "$seed" --out "$dir" --quiet
    code=$?  # 124: the time limit (a hang); other non-zero: a crash or an error
    wall=$(echo "$(date +%s.%N) - $start" | bc)
    echo "$name,$f,$seed,$code,$wall" >> "$status"
    echo "faults: $name seed $seed: exit $code, ${wall%.*} s" >&2
  done
done
python3 bench/faults/faults_table.py "$out"
