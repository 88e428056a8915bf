#!/usr/bin/env bash
# A large series split into shards run by GNU parallel on one machine (or, with
# --sshlogin, on several), then merged into exactly the unsharded result.
# Usage: scripts/experiment-parallel.sh FLAGFILE RUNS SHARDS OUT [build]
#   e.g. scripts/experiment-parallel.sh data/experiments/table1.flags 10000 8 out/t1-10k
set -euo pipefail
flagfile=$1 runs=$2 shards=$3 out=$4 build=${5:-build}
mkdir -p "$out.shards"
seq 1 "$shards" | parallel --halt now,fail=1 \
  "$build/boresight" experiment --flagfile="$flagfile" --runs="$runs" --threads=1 \
  --progress=never --shard={}/"$shards" --out="$out.shards/{}" '>' /dev/null
inputs=$(seq 1 "$shards" | sed "s|^|$out.shards/|" | paste -sd, -)
"$build/boresight" merge --inputs="$inputs" --out="$out"
