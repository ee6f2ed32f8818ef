#!/bin/bash
# Runs bench/batch/slurm_array.sh on a real, single-node Slurm started here, and checks that the merged
# shards give byte for byte the summary of the same batch run by one local `mc`. Run as root from the
# project root (Debian: apt-get install -y slurm-wlm munge):
#
#   bash bench/batch/slurm_check.sh
#
# It starts munged, slurmctld and slurmd in a temporary folder (their own key, socket, config, state, spool
# and logs; nothing under /etc is read or changed), submits a 2-task array and the dependent merge job as
# bench/batch/README.md shows, waits for both, resubmits one task (it must skip its finished runs), runs the
# local batch and compares summary.md, summary.csv and runs.csv with cmp. The daemons are stopped and the folder removed whatever happens (KEEP=1 keeps it).
# Exit: 0 PASS, 1 FAIL, 77 SKIP (no Slurm or munge, not root, or the daemons would not start here).
#
# Environment: SMARTOBJ (binary, default build/release/sim/cli/smartobj), SCENARIO (scenarios/office.yaml),
# RUNS (seeds per variant, 2), DURATION (simulated seconds per run, 30), TIMEOUT (seconds to wait for the
# jobs, 600), SLURM_PORT (first of the two TCP ports the daemons listen on, 6817).
set -uo pipefail

readonly SKIP=77
SMARTOBJ=$(realpath -m "${SMARTOBJ:-build/release/sim/cli/smartobj}")
SCENARIO=$(realpath -m "${SCENARIO:-scenarios/office.yaml}")
RUNS=${RUNS:-2}
DURATION=${DURATION:-30}
TIMEOUT=${TIMEOUT:-600}
SLURM_PORT=${SLURM_PORT:-6817}
ARRAY_SCRIPT=$(realpath -m "$(dirname "$0")/slurm_array.sh")
# The same variants as the README's example, so the check exercises its key.
BATCH_ARGS=(--duration "$DURATION" --vary radio.channel.shadowing_sigma_db=2,6)

skip() { echo "SKIP: $*"; exit "$SKIP"; }
fail() { echo "FAIL: $*"; exit 1; }

for tool in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$tool" >/dev/null || skip "$tool not found (Debian: apt-get install -y slurm-wlm munge)"
done
[[ $(id -u) == 0 ]] || skip "must run as root (the daemons run as root with SlurmUser=root)"
[[ -x $SMARTOBJ ]] || fail "$SMARTOBJ is not an executable (build first, or set SMARTOBJ)"
[[ -f $SCENARIO ]] || fail "$SCENARIO: no such scenario"

tmp=$(mktemp -d /tmp/smartobj-slurm-check.XXXXXX)
pids=()
teardown() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  if [[ ${KEEP:-0} == 1 ]]; then echo "kept $tmp"; else rm -rf "$tmp"; fi
}
trap teardown EXIT
trap 'exit 1' INT TERM

log_tail() { for f in "$tmp"/log/*.log; do echo "--- $f"; tail -n 15 "$f"; done; }
# Waits up to $1 seconds for the command after it to succeed.
wait_for() {
  local seconds=$1; shift
  for _ in $(seq $((seconds * 5))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.2; done
  return 1
}

mkdir -p "$tmp"/{munge,state,spool,log,out}
chmod 700 "$tmp"/munge
host=$(hostname -s)

# munge: a fresh key and socket of our own, so a system munged (if any) is neither used nor disturbed.
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --foreground --force --key-file="$tmp/munge/munge.key" --socket="$socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" --log-file="$tmp/log/munged.log" \
  >>"$tmp/log/munged.log" 2>&1 &
pids+=($!)
wait_for 10 test -S "$socket" || { log_tail; skip "munged did not start"; }

# One node with this machine's own CPUs and memory (slurmd refuses a node configured bigger than it is).
cpus=$(nproc)
memory_mb=$(awk '/^MemTotal:/ {print int($2 / 1024)}' /proc/meminfo)
cat >"$tmp/slurm.conf" <<EOF
ClusterName=smartobjcheck
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$SLURM_PORT
SlurmdPort=$((SLURM_PORT + 1))
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
MinJobAge=600
NodeName=$host CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=check Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf

slurmctld -D -f "$SLURM_CONF" >>"$tmp/log/slurmctld.stdout" 2>&1 &
pids+=($!)
wait_for 30 scontrol ping || { log_tail; skip "slurmctld did not answer (port $SLURM_PORT taken? set SLURM_PORT)"; }
slurmd -D -f "$SLURM_CONF" >>"$tmp/log/slurmd.stdout" 2>&1 &
pids+=($!)
node_idle() { sinfo -h -n "$host" -o %t | grep -qx idle; }
wait_for 30 node_idle || { log_tail; skip "node $host did not become idle"; }
echo "Slurm up: node $host, $cpus CPUs, $memory_mb MB, config $SLURM_CONF"

# The README's submission: the array, then the merge that waits for it (cancelled if a task fails, so a
# failure does not leave it waiting for ever).
out=$tmp/mc
job=$(sbatch --parsable --array=0-1 --cpus-per-task=1 --output="$tmp/out/array-%A_%a.out" \
  --export=ALL,SMARTOBJ="$SMARTOBJ",SCENARIO="$SCENARIO",RUNS="$RUNS",OUT="$out" \
  "$ARRAY_SCRIPT" "${BATCH_ARGS[@]}") || fail "sbatch of the array refused"
merge=$(sbatch --parsable --dependency=afterok:"$job" --kill-on-invalid-dep=yes --output="$tmp/out/merge-%j.out" \
  --wrap "$SMARTOBJ merge $out/shard-* --out $out/all") || fail "sbatch of the merge refused"
echo "submitted array job $job (2 tasks) and merge job $merge"

jobs_gone() { [[ -z $(squeue -h -j "$job,$merge" -o %i 2>/dev/null) ]]; }
wait_for "$TIMEOUT" jobs_gone || { squeue; fail "jobs not finished after $TIMEOUT s"; }
states=$(for id in "$job" "$merge"; do scontrol -o show job "$id"; done 2>&1 | grep -o 'JobState=[A-Z_]*')
echo "job states:" $states
if [[ -z $states ]] || grep -qvx JobState=COMPLETED <<<"$states"; then
  tail -n 20 "$tmp"/out/*.out
  fail "a job did not complete"
fi

# The README's resubmission of one task: its shard is done, so it runs nothing.
again=$(sbatch --parsable --array=1 --cpus-per-task=1 --output="$tmp/out/again-%A_%a.out" \
  --export=ALL,SMARTOBJ="$SMARTOBJ",SCENARIO="$SCENARIO",RUNS="$RUNS",OUT="$out",SHARDS=2 \
  "$ARRAY_SCRIPT" "${BATCH_ARGS[@]}") || fail "sbatch of the resubmitted task refused"
again_gone() { [[ -z $(squeue -h -j "$again" -o %i 2>/dev/null) ]]; }
wait_for "$TIMEOUT" again_gone || fail "resubmitted task not finished after $TIMEOUT s"
grep -q "already done, 0 to run" "$tmp"/out/again-*.out ||
  { tail -n 20 "$tmp"/out/again-*.out; fail "the resubmitted task did not skip its finished runs"; }
echo "resubmitted task 1 (job $again): its finished runs skipped"

"$SMARTOBJ" mc "$SCENARIO" --runs "$RUNS" --jobs "$cpus" --out "$tmp/local" "${BATCH_ARGS[@]}" >"$tmp/out/local.out" 2>&1 ||
  { tail -n 20 "$tmp/out/local.out"; fail "local mc failed"; }

for f in summary.md summary.csv runs.csv; do
  cmp "$out/all/$f" "$tmp/local/$f" || fail "$f of the merged Slurm shards differs from the local batch's"
done
echo "PASS: Slurm array of 2 shards + merge == one local mc (summary.md, summary.csv, runs.csv byte-identical)"
