#!/bin/bash
# Merges the shards of an opendraw sweep into table.csv and its plots (docs/clusters.md), once
# every array task has succeeded:
#   sbatch --dependency=afterok:$jobid scripts/slurm/sweep-merge.sbatch SWEEP.sweep.yaml [opendraw options]
#SBATCH --job-name=opendraw-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%j-merge.out
set -eu
sweep=$1
shift
exec "${OPENDRAW:-./build/opendraw}" sweep "$sweep" --merge "$@"
