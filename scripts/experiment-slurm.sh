#!/usr/bin/env bash
# A Slurm job array: one shard per array task, then a dependent merge job.
# Usage: scripts/experiment-slurm.sh FLAGFILE RUNS SHARDS OUT [build]
#   e.g. scripts/experiment-slurm.sh data/experiments/table2.flags 100000 64 /scratch/t2
# Each task runs `boresight experiment --shard=K/N` with K = SLURM_ARRAY_TASK_ID; the
# merge job combines the N shard directories into exactly the unsharded result.
set -euo pipefail
flagfile=$1 runs=$2 shards=$3 out=$4 build=${5:-build}
mkdir -p "$out.shards"
job=$(sbatch --parsable --array=1-"$shards" --cpus-per-task=1 --job-name=boresight-exp \
  --wrap="$build/boresight experiment --flagfile=$flagfile --runs=$runs --threads=1 \
--progress=never --shard=\${SLURM_ARRAY_TASK_ID}/$shards --out=$out.shards/\${SLURM_ARRAY_TASK_ID}")
inputs=$(seq 1 "$shards" | sed "s|^|$out.shards/|" | paste -sd, -)
sbatch --dependency=afterok:"$job" --job-name=boresight-merge \
  --wrap="$build/boresight merge --inputs=$inputs --out=$out"
echo "submitted array $job and its merge"
