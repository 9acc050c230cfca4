#!/bin/bash
# One shard of an opendraw sweep as a Slurm array task (docs/clusters.md):
#   jobid=$(sbatch --parsable --array=0-3 scripts/slurm/sweep-shard.sbatch SWEEP.sweep.yaml 4 [opendraw options])
# Before the time limit (or on preemption) Slurm signals this script, which passes the signal to
# opendraw: it checkpoints its running runs and exits 75, and the task requeues itself to go on
# from there. Set OPENDRAW to the binary if it is not ./build/opendraw.
#SBATCH --job-name=opendraw-shard
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --signal=B:USR1@120
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=slurm-%A_%a.out
set -u
sweep=$1 shards=$2
shift 2
opendraw=${OPENDRAW:-./build/opendraw}
pid=
signalled=
# A signal before opendraw starts is kept and passed on once it runs.
forward() {
  signalled=1
  if [ -n "$pid" ]; then kill -USR1 "$pid" 2>/dev/null; fi
}
trap forward USR1 TERM
"$opendraw" sweep "$sweep" --shard "$SLURM_ARRAY_TASK_ID/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --progress=log "$@" &
pid=$!
if [ -n "$signalled" ]; then kill -USR1 "$pid" 2>/dev/null; fi
# `wait` returns early when a trapped signal comes; wait again until opendraw has exited.
while :; do
  wait "$pid"
  rc=$?
  kill -0 "$pid" 2>/dev/null || break
done
# A task requeued this often makes no progress (a time limit shorter than one checkpoint's work):
# it stops, and the same sbatch line submitted again continues it.
max_requeues=${OPENDRAW_MAX_REQUEUES:-20}
if [ "$rc" -eq 75 ] && [ "${SLURM_RESTART_COUNT:-0}" -ge "$max_requeues" ]; then
  echo "opendraw-shard: checkpointed after $max_requeues requeues; not requeueing again (OPENDRAW_MAX_REQUEUES)"
elif [ "$rc" -eq 75 ]; then
  echo "opendraw-shard: checkpointed; requeueing task ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
  # This task alone: the array's id would requeue its other tasks too.
  scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
fi
exit "$rc"
