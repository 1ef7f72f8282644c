#!/usr/bin/env bash
# Fits every session of a dataset on a Slurm cluster: one array task per shard, each task
# `chaserig fit DATASET --shard K/N` on its own node's cores. The shards write disjoint FIT_JSONs
# under DATASET/derivatives/chaserig-fit/ (and the same dataset_description.json, atomically), so
# together they are byte for byte one whole-dataset run; a failed task is re-run on its own.
#
#   sbatch --array=1-20 scripts/slurm-fit.sh /shared/study      # 20 shards
#   SHARDS=20 sbatch --array=7 scripts/slurm-fit.sh /shared/study   # re-run shard 7 of the 20
#
# Without Slurm, GNU parallel does the same on one machine or over ssh (--sshlogin):
#   parallel -j4 chaserig fit /shared/study --shard {}/4 ::: 1 2 3 4
#
# Array ids run from 1 (K of K/N). CHASERIG (default: chaserig on PATH) and SHARDS (default: the
# array's task count) override; further arguments go to chaserig fit (e.g. --method paper).
#SBATCH --job-name=chaserig-fit
#SBATCH --cpus-per-task=4
#SBATCH --mem=2G
#SBATCH --time=01:00:00
#SBATCH --output=chaserig-fit-%A_%a.log
set -euo pipefail
dataset="${1:?usage: sbatch --array=1-N scripts/slurm-fit.sh DATASET [fit options...]}"
shift
shards="${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?run as an array job (sbatch --array=1-N) or set SHARDS}}"
task="${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=1-N}"
exec "${CHASERIG:-chaserig}" fit "$dataset" --shard "$task/$shards" "$@"
