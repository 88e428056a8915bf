#!/usr/bin/env bash
# Large-campaign scale runs of `boresight adjust` (docs/performance.md): 100 images from
# +25 to -25 deg, 20 markers and an N x N object grid all seen in every image, so
# observations = 100 * (20 + N^2): N = 10, 34, 100 give 12,000, 117,600 and 1,002,000.
# Each size is adjusted under /usr/bin/time -v (wall time, peak memory); the time per
# Levenberg-Marquardt iteration, the linear solver's and the covariance's time come from
# adjust's own "timing:" line (Ceres' clocks). REPS=k (default 1) repeats each adjustment
# and takes the median wall time (peak memory: the largest). THREADS=n is adjust's
# --threads (unset: adjust's default, all cores); SCHUR=ceres runs Ceres' DENSE_SCHUR
# instead of the batched step (unset: adjust's default, batched). Unset, neither flag is
# passed, so the script also runs an older build (a baseline) that has neither.
# Usage: [REPS=k] [THREADS=n] [SCHUR=batched|ceres] scripts/scale.sh [BUILD_DIR] [OUT_DIR] [GRIDS...]
set -euo pipefail
build=${1:-build}
out=${2:-out/scale}
shift $(( $# > 2 ? 2 : $# ))
grids=("$@")
[ ${#grids[@]} -eq 0 ] && grids=(10 34 100)
bin="$build/boresight"
[ -x "$bin" ] || { echo "scale.sh: no $bin (build the boresight target)" >&2; exit 2; }
mkdir -p "$out"

# field, seconds, median, timing, adjust_runs, adjust_columns
source "$(dirname "$0")/scale-lib.sh"

printf "| grid | observations | simulate s | adjust wall s | CPU s | iterations | s / iteration (median) | linear solver s | covariance s | solver | eliminator | covariance parts | peak RSS GiB |\n"
printf "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
for n in "${grids[@]}"; do
  dir="$out/grid$n"
  rm -rf "$dir"
  mkdir -p "$dir"
  /usr/bin/time -v "$bin" simulate --seed=1 --n_images=100 --pitch_from_deg=25 \
    --pitch_to_deg=-25 --n_markers=20 --marker_separation_m=300 --object_grid="$n" \
    --object_grid_side_m=6000 --out="$dir/set" >"$dir/simulate.out" 2>"$dir/simulate.time"
  obs=$(($(wc -l <"$dir/set/observations.csv") - 1))
  adjust_runs "$bin" "$dir/set" "$dir"
  wall="Elapsed (wall clock) time (h:mm:ss or m:ss)"
  sim_s=$(field "$dir/simulate.time" "$wall" | seconds)
  printf "| %s | %s | %s | %s |\n" "$n" "$obs" "$sim_s" "$(adjust_columns "$dir")"
done
