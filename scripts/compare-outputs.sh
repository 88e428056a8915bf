#!/usr/bin/env bash
# "Nothing moved": runs the bundled examples and the paper's experiments with two builds of
# boresight into the same output path (reports name their paths) and lists every file that
# differs, with the largest relative difference of its numbers. Wall-time lines differ
# always; table.md and the plan outputs should not.
# Usage: scripts/compare-outputs.sh OLD_BINARY NEW_BINARY [WORK_DIR]
set -euo pipefail
old=$(realpath "$1"); new=$(realpath "$2"); work=${3:-/tmp/boresight-compare}
cd "$(dirname "$0")/.."
run() {  # run BINARY DEST: every output under $work/out, then moved to DEST
  local b=$1 o=$work/out
  rm -rf "$o" && mkdir -p "$o"
  for t in 1 2 3 4; do
    "$b" experiment --flagfile=data/experiments/table$t.flags --out=$o/exp$t >$o/exp$t.stdout 2>&1
  done
  "$b" simulate --flagfile=data/experiments/table1.flags --seed=1 --out=$o/sim >/dev/null 2>&1
  "$b" calibrate --dataset=$o/sim --solver=all --out=$o/calsim >$o/calsim.stdout 2>&1
  "$b" calibrate --dataset=data/examples/campaign --out=$o/cal >$o/cal.stdout 2>&1
  "$b" georef --dataset=data/examples/campaign --calibration=$o/cal/calibration.csv \
    --out=$o/geo >$o/geo.stdout 2>&1
  "$b" adjust --dataset=data/examples/campaign --out=$o/adj >$o/adj.stdout 2>&1
  "$b" plan --flagfile=data/experiments/table1.flags >$o/plan1.stdout 2>&1
  "$b" plan --flagfile=data/experiments/table3.flags --row=1 >$o/plan3.stdout 2>&1
  rm -rf "$2" && mv "$o" "$2"
}
run "$old" "$work/old"
run "$new" "$work/new"
python3 - "$work/old" "$work/new" <<'PY'
import os, sys
old, new = sys.argv[1], sys.argv[2]
for root, _, files in sorted(os.walk(old)):
    for f in sorted(files):
        a = os.path.join(root, f); b = new + a[len(old):]
        rel = a[len(old) + 1:]
        if not os.path.exists(b): print(f"missing in new: {rel}"); continue
        ta, tb = open(a, 'rb').read(), open(b, 'rb').read()
        if ta == tb: continue
        worst = 0.0
        for la, lb in zip(ta.decode(errors='replace').split('\n'), tb.decode(errors='replace').split('\n')):
            for u, v in zip(la.replace(' ', ',').split(','), lb.replace(' ', ',').split(',')):
                if u == v: continue
                try: x, y = float(u), float(v)
                except ValueError: continue
                worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1e-300))
        print(f"differs: {rel}  (largest relative difference of a number: {worst:.2g})")
PY
