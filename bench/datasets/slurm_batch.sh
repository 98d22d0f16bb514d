#!/usr/bin/env bash
# bench/datasets/slurm_batch.sh — one manifest as a Slurm job array: array task K meshes shard
# K of N (`certmesh batch --shard K/N`, N = the array's size), all into one OUT folder on the
# cluster's shared file system; a last job merges the shards' summaries (`--merge`).
#
#   jid=$(sbatch --parsable --array=1-16 bench/datasets/slurm_batch.sh MANIFEST OUT [mesh options])
#   sbatch --dependency=afterany:$jid --wrap "certmesh batch --merge OUT -o OUT"
#
# Run again with the same arguments after a task failed or timed out: finished inputs are
# resumed (skipped), so only the rest is meshed. Memory per task is what one input needs
# times -j (the summary's peak_rss_kib column of a small run tells). CERTMESH picks the
# binary (default `certmesh` from PATH).
#SBATCH --job-name=certmesh-batch
#SBATCH --cpus-per-task=2
#SBATCH --mem-per-cpu=2G
#SBATCH --time=04:00:00
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: sbatch --array=1-N slurm_batch.sh MANIFEST OUT [mesh options]" >&2; exit 2; }
: "${SLURM_ARRAY_TASK_ID:?run as a Slurm job array (sbatch --array=1-N)}"
: "${SLURM_ARRAY_TASK_COUNT:?run as a Slurm job array (sbatch --array=1-N)}"
manifest=$1; out=$2; shift 2
# exit 1 means "some input failed" (it is in the table): the task itself did its work
"${CERTMESH:-certmesh}" batch "$manifest" -o "$out" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  -j "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@" || [ $? -eq 1 ]
