#!/usr/bin/env bash
# ctest -L slurm (docs/clusters.md): opendraw's Slurm job scripts on a real one-node Slurm.
# Installs slurm-wlm and munge (scripts/install-deps.sh --slurm), starts munged, slurmctld and
# slurmd with their own key, socket, ports and state in a temporary folder, and stops them at the
# end whatever happens. Then:
#   1. a 4-shard job array of a small map plus a merge that depends on it (afterok): the merged
#      table equals the local unsharded run's byte for byte;
#   2. the same with a 1-minute time limit, --signal=B:USR1@40 and --requeue, on runs too long
#      for one attempt: Slurm's signal checkpoints them, the tasks requeue and resume, and the
#      merged table is still the local one.
# Exit 77 (ctest: skipped) only where Slurm cannot start here: not root, or no package archive.
# Usage: slurm_cluster_test.sh OPENDRAW_BINARY
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
opendraw=$(realpath "${1:-$root/build/opendraw}")
skip() {
  echo "SKIPPED: $*"
  exit 77
}
fail() {
  echo "FAILED: $*" >&2
  exit 1
}
[ "$(id -u)" -eq 0 ] || skip "starting munged, slurmctld and slurmd needs root"
bash "$root/scripts/install-deps.sh" --slurm || skip "slurm-wlm and munge cannot be installed here"

T=$(mktemp -d /tmp/opendraw_slurm.XXXXXX)
chmod 755 "$T"
mkdir -p "$T/state" "$T/spool" "$T/log" "$T/work"
pids=()
cleanup() {
  local rc=$?
  cd /  # out of the folder this removes (and out of the processes matched below)
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for _ in 1 2 3 4 5 6 7 8 9 10; do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.5
  done
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  # Job scripts, their opendraw and the step daemons still running (a failed or stopped case) go
  # too: every process whose working folder, command line or open files are in this test's
  # folder, and nothing else.
  for pass in 1 2; do
    for d in /proc/[0-9]*; do
      p=${d#/proc/}
      [ "$p" = $$ ] && continue
      if readlink "$d/cwd" 2>/dev/null | grep -q "^$T" || tr '\0' ' ' <"$d/cmdline" 2>/dev/null | grep -q "$T/" ||
        ls -l "$d/fd" 2>/dev/null | grep -q "$T/"; then
        kill -9 "$p" 2>/dev/null || true
      fi
    done
    sleep 0.5
  done
  if [ $rc -ne 0 ] && [ $rc -ne 77 ]; then
    echo "--- logs ($T/log) ---"
    tail -n 20 "$T"/log/* "$T"/work/*/slurm-*.out 2>/dev/null || true
  fi
  rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
host=$(hostname -s)
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done

dd if=/dev/urandom of="$T/munge.key" bs=1 count=1024 status=none
chmod 400 "$T/munge.key"
munged -F --force --key-file="$T/munge.key" --socket="$T/munge.socket" --pid-file="$T/munged.pid" \
  --log-file="$T/log/munged.log" --seed-file="$T/munged.seed" >"$T/log/munged.out" 2>&1 &
pids+=($!)

cat >"$T/slurm.conf" <<CONF
ClusterName=opendrawtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
# cred_expire is also how long a requeued job waits before it may start again (default 120 s).
AuthInfo=socket=$T/munge.socket,cred_expire=10
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Schedule every 2 s: a requeued job must start when it becomes eligible, or it starts late with
# the end time of its planned start, and the time-limit signal comes at once.
SchedulerParameters=sched_interval=2,bf_interval=2
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
SwitchType=switch/none
MinJobAge=3600
KillWait=10
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
for _ in $(seq 1 50); do [ -S "$T/munge.socket" ] && break; sleep 0.1; done
[ -S "$T/munge.socket" ] || fail "munged did not start: $(cat "$T/log/munged.out")"
slurmctld -D -f "$SLURM_CONF" >"$T/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$T/log/slurmd.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 1 60); do
  if sinfo -h -o %t 2>/dev/null | grep -q idle; then up=1; break; fi
  sleep 0.5
done
[ $up -eq 1 ] || fail "the node did not come up: $(tail -n 5 "$T/log/slurmctld.log" "$T/log/slurmd.log" 2>&1)"
echo "slurm 22.05 up on $host (ports $ctld_port, $slurmd_port) in $T"

job_state() { scontrol show job "$1" -o 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2; }
# Waits for job $1 to end, at most $2 seconds; sets $state. It runs in this shell (not in $(...)),
# so that a signal to the test is handled within a second and the cleanup runs.
wait_job() {
  local id=$1 limit=$2 start=$SECONDS
  while :; do
    state=$(job_state "$id")
    case "$state" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | DEADLINE) return ;; esac
    if [ $((SECONDS - start)) -gt "$limit" ]; then state="still $state after $limit s"; return; fi
    sleep 1
  done
}

# Submits SWEEP as a job array of SHARDS tasks (sbatch options before --, opendraw's after it) and
# its merge after them, into ./cluster, then waits for the merge at most LIMIT s; sets $state.
run_sharded() {
  local sweep=$1 shards=$2 limit=$3 array merge
  shift 3
  local sbatch_opts=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do sbatch_opts+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  array=$(sbatch --parsable --array=0-$((shards - 1)) --cpus-per-task=1 "${sbatch_opts[@]}" \
    "$root/scripts/slurm/sweep-shard.sbatch" "$sweep" "$shards" --out cluster "$@")
  merge=$(sbatch --parsable --dependency="afterok:$array" "$root/scripts/slurm/sweep-merge.sbatch" "$sweep" --out cluster)
  wait_job "$merge" "$limit"
}

export OPENDRAW="$opendraw"
cd "$T/work"

# Case 1: 4 shards and a merge.
mkdir case1 && cd case1
cat >tiny.yaml <<'YAML'
name: tiny
numerics: {nodes: 20}
time: {end_s: 0.1, sample_interval_s: 1.0e-3}
YAML
cat >map.sweep.yaml <<'YAML'
name: map
scene: tiny.yaml
grid:
  machine.speed_m_per_min: [1300, 1400, 1500, 1600]
  machine.draw: [0.03, 0.04]
plots:
  - {kind: map, name: map, x: machine.speed_m_per_min, y: machine.draw}
YAML
run_sharded map.sweep.yaml 4 240 --time=5
[ "$state" = COMPLETED ] || fail "case 1: the merge job ended $state"
"$opendraw" sweep map.sweep.yaml --out local --quiet
cmp local/table.csv cluster/table.csv || fail "case 1: the merged table differs from the local run's"
[ -f cluster/map.png ] || fail "case 1: the merge drew no map"
echo "case 1: 4 shards and the merge: the merged table equals the local run's ($(wc -l <cluster/table.csv) lines)"
cd ..

# Case 2: runs longer than the 1-minute limit; Slurm signals 40 s before it.
mkdir case2 && cd case2
cat >long.yaml <<'YAML'
name: long
numerics: {integrator: richardson_euler}
time: {end_s: 40, sample_interval_s: 1.0e-3}
YAML
cat >req.sweep.yaml <<'YAML'
name: req
scene: long.yaml
grid:
  machine.speed_m_per_min: [1400, 1500]
YAML
run_sharded req.sweep.yaml 2 900 --time=1 --signal=B:USR1@40 -- --progress=log:10
[ "$state" = COMPLETED ] || fail "case 2: the merge job ended $state"
logs=$(cat slurm-*.out)
checkpoints=$(grep -c 'checkpointed at t =' <<<"$logs" || true)
resumes=$(grep -c '1 resumed from checkpoints' <<<"$logs" || true)
[ "$checkpoints" -ge 1 ] || fail "case 2: no run was checkpointed"
[ "$resumes" -ge 1 ] || fail "case 2: no run was resumed"
grep -q '^progress req/' <<<"$logs" || fail "case 2: no progress line in the job logs"
"$opendraw" sweep req.sweep.yaml --out local --quiet --jobs 2
cmp local/table.csv cluster/table.csv || fail "case 2: the merged table differs from the local run's"
echo "case 2: $checkpoints checkpoints on Slurm's signal, $resumes resumed attempts after requeueing: the merged table equals the local run's"
echo "PASSED"
