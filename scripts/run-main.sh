#!/usr/bin/env bash
# The README's main job on bundled data: simulate the paper's Table 1 scenario, validate
# and summarise the image set, then calibrate it with every solver side by side.
# Output goes to out/ (replaced on every run).
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
rm -rf out/table1-sim out/table1-calib
mkdir -p out
"$build/boresight" simulate --flagfile=data/experiments/table1.flags --seed=1 --out=out/table1-sim
"$build/boresight" validate --dataset=out/table1-sim
"$build/boresight" calibrate --dataset=out/table1-sim --solver=all --out=out/table1-calib
echo "report: out/table1-calib/report.md"
