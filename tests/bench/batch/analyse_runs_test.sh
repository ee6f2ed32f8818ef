#!/bin/bash
# bench/batch/analyse_runs.py on a tiny batch: one row per variant and metric, and the numbers summary.csv has.
# Usage: analyse_runs_test.sh SMARTOBJ (from the project root). Exit 77 (skipped) without python3.
set -euo pipefail
command -v python3 >/dev/null || { echo "SKIP: no python3 on PATH"; exit 77; }
smartobj=$1
dir=$(mktemp -d /tmp/smartobj-analyse-runs.XXXXXX)
trap 'rm -rf "$dir"' EXIT
"$smartobj" mc scenarios/office.yaml --runs 2 --duration 2 --jobs 2 --out "$dir/mc" \
  --vary robot.odometry_error.wheel_sigma_per_sqrt_m=0.002,0.02 >"$dir/mc.log" 2>&1 || { cat "$dir/mc.log"; exit 1; }
python3 bench/batch/analyse_runs.py "$dir/mc" --metric odometry_final_error_m --metric distance_m >"$dir/table.txt"
cat "$dir/table.txt"
[[ $(wc -l <"$dir/table.txt") == 5 ]] || { echo "FAIL: expected a header and 4 rows"; exit 1; }
# Every row's mean and interval are summary.csv's (same interval, same six significant digits).
tail -n +2 "$dir/table.txt" | while read -r variant metric runs n mean ci; do
  row=$(grep "^metric,$variant,,,$metric," "$dir/mc/summary.csv") || { echo "FAIL: $variant $metric not in summary.csv"; exit 1; }
  IFS=, read -r _ _ _ _ _ _ csv_n csv_mean _ _ low high _ <<<"$row"
  [[ $runs == 2 && $n == "$csv_n" && $mean == "$csv_mean" && $ci == "[$low, $high]" ]] ||
    { echo "FAIL: $variant $metric: table '$n $mean $ci', summary.csv '$csv_n $csv_mean [$low, $high]'"; exit 1; }
done
python3 bench/batch/analyse_runs.py "$dir/mc" --metric no_such_metric 2>"$dir/err.txt" && { echo "FAIL: unknown metric accepted"; exit 1; }
grep -q "has no column no_such_metric" "$dir/err.txt" || { cat "$dir/err.txt"; exit 1; }
echo "PASS"
