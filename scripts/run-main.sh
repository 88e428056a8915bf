#!/usr/bin/env bash
# The README's main job: the paper's Table 1 as a Monte-Carlo experiment (every row,
# 100 runs, fuzzy observer, iterated LS, Ceres and the Cramer-Rao bound side by side;
# a few seconds on 2 cores), then one simulated image set calibrated with every solver
# as a worked example of the single-run commands. Output goes to out/ (replaced).
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
rm -rf out/table1-experiment out/table1-sim out/table1-calib
mkdir -p out
"$build/boresight" experiment --flagfile=data/experiments/table1.flags --runs=100 \
  --out=out/table1-experiment
"$build/boresight" simulate --flagfile=data/experiments/table1.flags --seed=1 --out=out/table1-sim
"$build/boresight" validate --dataset=out/table1-sim >/dev/null
"$build/boresight" calibrate --dataset=out/table1-sim --solver=all --out=out/table1-calib
echo "table: out/table1-experiment/table.md   single run: out/table1-calib/report.md"
