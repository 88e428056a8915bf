#!/usr/bin/env bash
# Sparse multi-pass scale runs of `boresight adjust` (issue 17; scripts/scale.sh is the
# dense one, every point in every image). P passes (one a day over the target, odd ones
# ascending), each a nadir strip of 100 images whose aim steps 600 m along track
# (--aim_step_m) on a 2000 x 2000 px sensor at 3 m/px: a 6000 m footprint, so a point
# is seen in footprint / step = 10 images (11 where a footprint edge grazes it). Each
# pass has a 400 x 25 object grid (10,000 tie points) and a 20 x 5 marker grid (100
# control points) over 62.4 km along x 5.4 km across, whose along-track ends lie half a
# step inside the place where coverage falls below 3: sightings run from 3 at the ends
# through 10 inside. Per pass 10,100 points and ~96,100 observations: P = 2 gives
# 192,249, P = 20 1,922,510 (200,000 tie points, 2,000 control points), the issue's
# 200k -> 2M family. A set of P passes is the first P passes of a larger one.
# Centroid noise of 0.3 px before the rounding: in a straight nadir strip a point's
# row is nearly the same in all its images, so without it their rounding errors are one
# error, which the point's position absorbs (adjust's sigma0 on this script's 2-pass
# set: 0.92 with --centroid_sigma_px=0, 0.98 as here).
# Columns: the set (images, points, control points, observations, sightings per point
# min / median / max over every point, its size on disk), simulate's wall time and peak
# memory (/usr/bin/time -v), then as scale.sh adjust's wall time, CPU, iterations, time
# per Levenberg-Marquardt iteration, linear solver and covariance seconds from adjust's
# "timing:" line, the parts the covariance held the reduced system in, and its peak
# memory. REPS=k (default 1) repeats each adjustment and takes the median wall time
# (peak memory: the largest); THREADS=n and SCHUR= as in scale.sh; ADJUST=0 simulates
# and counts only (the adjust columns are then "-").
# Usage: [REPS=k] [THREADS=n] [SCHUR=batched|ceres] [ADJUST=0] scripts/scale-sparse.sh [BUILD_DIR] [OUT_DIR] [PASSES...]
set -euo pipefail
build=${1:-build}
out=${2:-out/scale-sparse}
shift $(( $# > 2 ? 2 : $# ))
passes=("$@")
[ ${#passes[@]} -eq 0 ] && passes=(2 20)
bin="$build/boresight"
[ -x "$bin" ] || { echo "scale-sparse.sh: no $bin (build the boresight target)" >&2; exit 2; }
for p in "${passes[@]}"; do
  [[ "$p" =~ ^[1-9][0-9]*$ ]] || { echo "scale-sparse.sh: passes must be integers >= 1, found '$p'" >&2; exit 2; }
done
mkdir -p "$out"

# field, seconds, median, gib, timing, adjust_runs, adjust_columns
source "$(dirname "$0")/scale-lib.sh"
wall="Elapsed (wall clock) time (h:mm:ss or m:ss)"
rss="Maximum resident set size (kbytes)"

printf "| passes | images | points | control points | observations | sightings min / median / max | set MiB | simulate s | simulate peak RSS GiB | adjust wall s | CPU s | iterations | s / iteration (median) | linear solver s | covariance s | solver | eliminator | covariance parts | peak RSS GiB |\n"
printf "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
for p in "${passes[@]}"; do
  dir="$out/passes$p"
  rm -rf "$dir"
  mkdir -p "$dir"
  /usr/bin/time -v "$bin" simulate --seed=1 --campaign_passes="$p" \
    --campaign_days=$((p - 1)) --n_images=100 --pitch_from_deg=0 --pitch_to_deg=0 \
    --aim=target --aim_step_m=600 --pointing_error_m=0 --sensor_cols=2000 \
    --sensor_rows=2000 --object_grid=400 --object_grid_rows=25 \
    --object_grid_side_m=62400 --object_grid_cross_m=5400 --marker_grid=20 \
    --marker_grid_rows=5 --marker_grid_side_m=62400 --marker_grid_cross_m=5400 \
    --centroid_sigma_px=0.3 --out="$dir/set" >"$dir/simulate.out" 2>"$dir/simulate.time"
  set_dir="$dir/set"
  images=$(($(wc -l <"$set_dir/images.csv") - 1))
  points=$(($(wc -l <"$set_dir/points.csv") - 1))
  control=$(awk -F, 'NR > 1 && $2 == "control"' "$set_dir/points.csv" | wc -l)
  obs=$(($(wc -l <"$set_dir/observations.csv") - 1))
  # Sightings per point (points never observed count as 0).
  sightings=$(awk -F, 'FNR == 1 { next } FILENAME ~ /points/ { n[$1] = 0; next }
                       { ++n[$2] } END { for (k in n) print n[k] }' \
    "$set_dir/points.csv" "$set_dir/observations.csv" | sort -g |
    awk '{ v[NR] = $1 } END { m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2;
                              printf "%d / %g / %d", v[1], m, v[NR] }')
  awk -F, 'FNR == 1 { next } FILENAME ~ /points/ { n[$1] = 0; next } { ++n[$2] }
           END { for (k in n) ++h[n[k]]; for (s in h) print s, h[s] }' \
    "$set_dir/points.csv" "$set_dir/observations.csv" | sort -g >"$dir/sightings.txt"
  set_mib=$(du -sm "$set_dir" | cut -f1)
  sim_s=$(field "$dir/simulate.time" "$wall" | seconds)
  sim_gib=$(gib "$(field "$dir/simulate.time" "$rss")")
  row_adjust="- | - | - | - | - | - | - | - | - | -"
  if [ "${ADJUST:-1}" != 0 ]; then
    adjust_runs "$bin" "$set_dir" "$dir"
    row_adjust=$(adjust_columns "$dir")
  fi
  printf "| %s | %s | %s | %s | %s | %s | %s | %s | %.2f | %s |\n" "$p" "$images" "$points" \
    "$control" "$obs" "$sightings" "$set_mib" "$sim_s" "$sim_gib" "$row_adjust"
done
