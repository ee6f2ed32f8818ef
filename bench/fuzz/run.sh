#!/usr/bin/env bash
# The fuzzers' long run: each libFuzzer target of tests/fuzz for RUNS executions (default 10^7) or MAX_S seconds,
# whichever comes first, from its seeds (the same as the CI's short run) into a corpus kept under OUT, so a second
# run continues where the first stopped. One line per target goes to OUT/results.csv: executions, seconds,
# executions per second, the corpus size, and whether it ended clean (a finding leaves crash-*/timeout-*/leak-*
# files in OUT/<target>/ and libFuzzer's report in OUT/<target>.log).
#   bench/fuzz/run.sh [OUT] [TARGET...]      (OUT default runs/fuzz; targets default all five)
# Knobs: RUNS (10000000), MAX_S (0: no limit), BUILD (build/fuzz, made by `bash .ci/setup.sh fuzz`). Run it
# niced on a shared machine: `nice -n 10 bench/fuzz/run.sh`.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build=${BUILD:-build/fuzz}
out=${1:-runs/fuzz}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(scenario_fuzz replay_fuzz block_file_fuzz protocol_fuzz cloud_fuzz)
runs=${RUNS:-10000000}
max_s=${MAX_S:-0}
mkdir -p "$out"
results="$out/results.csv"
[[ -f "$results" ]] || echo "target,executions,seconds,exec_per_s,corpus,findings,exit_code" > "$results"

# The seeds and options of each target, as tests/fuzz/CMakeLists.txt gives them to the CI's short run.
options() {
  case "$1" in
    scenario_fuzz) echo "-max_len=16384 -dict=tests/fuzz/scenario.dict scenarios tests/sim/scenario/valid tests/sim/scenario/malformed" ;;
    replay_fuzz) echo "-max_len=16384 -dict=tests/fuzz/replay.dict tests/core/slam/data tests/fuzz/corpus/replay" ;;
    block_file_fuzz) echo "-max_len=16384 -dict=tests/fuzz/block_file.dict tests/fuzz/corpus/block_file" ;;
    protocol_fuzz) echo "-max_len=1024 -dict=tests/fuzz/protocol.dict" ;;
    cloud_fuzz) echo "-max_len=4096 -len_control=0" ;;
    *) echo "bench/fuzz/run.sh: unknown target $1" >&2; exit 1 ;;
  esac
}

status=0
for t in "${targets[@]}"; do
  opts=$(options "$t") || exit 1
  [[ -x "$build/tests/fuzz/$t" ]] || { echo "bench/fuzz/run.sh: $build/tests/fuzz/$t is missing: bash .ci/setup.sh fuzz" >&2; exit 1; }
  corpus="$out/$t"
  mkdir -p "$corpus"
  start=$(date +%s.%N)
  # -artifact_prefix: findings land beside the corpus; -print_final_stats: the execution count to report.
  # shellcheck disable=SC2086
  "$build/tests/fuzz/$t" -runs="$runs" -max_total_time="$max_s" -timeout=30 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$corpus/" "$corpus" $opts > "$out/$t.log" 2>&1
  code=$?
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$t.log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$out/$t.log" | tail -1)
  findings=$(find "$corpus" -maxdepth 1 \( -name 'crash-*' -o -name 'timeout-*' -o -name 'leak-*' -o -name 'oom-*' \) | wc -l)
  files=$(find "$corpus" -maxdepth 1 -type f ! -name 'crash-*' ! -name 'timeout-*' ! -name 'leak-*' ! -name 'oom-*' | wc -l)
  echo "$t,${execs:-?},${seconds%.*},${rate:-?},$files,$findings,$code" >> "$results"
  echo "fuzz: $t: ${execs:-?} executions in ${seconds%.*} s (${rate:-?}/s), $findings findings, exit $code" >&2
  ((code == 0 && findings == 0)) || status=1
done
cat "$results"
exit $status
