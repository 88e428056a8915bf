#!/usr/bin/env bash
# Large-campaign scale runs of `boresight adjust` (docs/performance.md): 100 images from
# +25 to -25 deg, 20 markers and an N x N object grid all seen in every image, so
# observations = 100 * (20 + N^2): N = 10, 32, 100 give ~12k, ~104k, ~1.0M. Each size is
# adjusted twice under /usr/bin/time -v, to convergence and with one Levenberg-Marquardt
# iteration; time per iteration = (T_full - T_one) / (iterations - 1), which removes
# reading, set-up, covariance and writing (AdjustResult has no per-iteration timings).
# REPS=k (default 1) repeats each pair and takes the median wall times (peak memory: max).
# N = 34 (117,600 observations) is the first grid above the dense covariance's 4000
# free parameters, where that O(n^3) step and the per-point CE90 drop out of the wall.
# Usage: [REPS=k] [THREADS=n] scripts/scale.sh [BUILD_DIR] [OUT_DIR] [GRIDS...]
set -euo pipefail
build=${1:-build}
out=${2:-out/scale}
shift $(( $# > 2 ? 2 : $# ))
grids=("$@")
[ ${#grids[@]} -eq 0 ] && grids=(10 32 100)
threads=${THREADS:-0}
bin="$build/boresight"
[ -x "$bin" ] || { echo "scale.sh: no $bin (build the boresight target)" >&2; exit 2; }
mkdir -p "$out"

field() {  # field FILE "label": the value after "label: " in /usr/bin/time -v output
  sed -n "s/^[[:space:]]*$2: //p" "$1"
}
seconds() {  # h:mm:ss or m:ss.ss -> seconds
  awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; print s }'
}

printf "| grid | images | observations | simulate s | adjust wall s | iterations | s / iteration | peak RSS GiB | one-iteration wall s | one-iteration peak GiB |\n"
printf "|---|---|---|---|---|---|---|---|---|---|\n"
for n in "${grids[@]}"; do
  dir="$out/grid$n"
  rm -rf "$dir"
  mkdir -p "$dir"
  /usr/bin/time -v "$bin" simulate --seed=1 --n_images=100 --pitch_from_deg=25 \
    --pitch_to_deg=-25 --n_markers=20 --marker_separation_m=300 --object_grid="$n" \
    --object_grid_side_m=6000 --out="$dir/set" >"$dir/simulate.out" 2>"$dir/simulate.time"
  obs=$(($(wc -l <"$dir/set/observations.csv") - 1))
  images=$(($(wc -l <"$dir/set/images.csv") - 1))
  for rep in $(seq 1 "${REPS:-1}"); do
    for mode in full one; do
      extra=()
      [ "$mode" = one ] && extra=(--adjust_max_iterations=1)
      rm -rf "$dir/adjust-$mode"
      /usr/bin/time -v "$bin" adjust --dataset="$dir/set" --out="$dir/adjust-$mode" \
        --compare=false --threads="$threads" "${extra[@]}" \
        >"$dir/adjust-$mode.out" 2>"$dir/adjust-$mode.time.$rep"
    done
  done
  wall="Elapsed (wall clock) time (h:mm:ss or m:ss)"
  sim_s=$(field "$dir/simulate.time" "$wall" | seconds)
  median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
  full_s=$(for f in "$dir"/adjust-full.time.*; do field "$f" "$wall" | seconds; done | median)
  one_s=$(for f in "$dir"/adjust-one.time.*; do field "$f" "$wall" | seconds; done | median)
  rss="Maximum resident set size (kbytes)"
  full_kb=$(for f in "$dir"/adjust-full.time.*; do field "$f" "$rss"; done | sort -g | tail -1)
  one_kb=$(for f in "$dir"/adjust-one.time.*; do field "$f" "$rss"; done | sort -g | tail -1)
  iters=$(sed -n 's/^- \([0-9]*\) iterations.*/\1/p' "$dir/adjust-full/report.md" | head -1)
  per_iter=$(awk -v f="$full_s" -v o="$one_s" -v k="$iters" \
    'BEGIN { if (k > 1) printf "%.3f", (f - o) / (k - 1); else print "n/a" }')
  printf "| %s | %s | %s | %s | %s | %s | %s | %.2f | %s | %.2f |\n" "$n" "$images" "$obs" \
    "$sim_s" "$full_s" "$iters" "$per_iter" "$(echo "$full_kb / 1048576" | bc -l)" \
    "$one_s" "$(echo "$one_kb / 1048576" | bc -l)"
done
