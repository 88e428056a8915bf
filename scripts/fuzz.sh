#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan+UBSan) in build-fuzz and runs each
# for SECONDS (one process each, one after the other, so it stays on one core), seeded
# from the same file of tests/data/good, data/examples/table1 and tests/data/bad/*.
# Prints executions and findings per reader; exits 1 if any reader had a finding.
# usage: scripts/fuzz.sh SECONDS [target ...]   (targets: see fuzz/CMakeLists.txt)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${BORESIGHT_FUZZ_BUILD:-$root/build-fuzz}"
if [[ $# -lt 1 || ! "$1" =~ ^[0-9]+$ || "$1" -lt 1 ]]; then
  echo "usage: scripts/fuzz.sh SECONDS [target ...]  (SECONDS: an integer >= 1)" >&2
  exit 2
fi
seconds="$1"
shift
all=(camera images points observations eop truth_cameras truth_points truth_images
     calibration terrain opencv_yaml opencv_json)
targets=("${@:-${all[@]}}")

# File each target's input becomes (relative to an image set); seeds are the same file.
file_of() {
  case "$1" in
    truth_*) echo "truth/${1#truth_}.csv" ;;
    opencv_*) echo "opencv.${1#opencv_}" ;;
    *) echo "$1.csv" ;;
  esac
}

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DBORESIGHT_FUZZ=ON \
    -DBORESIGHT_SANITIZE=address,undefined -DBORESIGHT_BUILD_TESTS=OFF \
    -DBORESIGHT_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$build" -j2 --target "${targets[@]/#/fuzz_}" >/dev/null

# UBSan only prints by default; halting makes libFuzzer keep the input as a crash.
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
status=0
printf '%-14s %8s %12s %6s %s\n' reader seconds executions cov findings
for t in "${targets[@]}"; do
  work="$build/fuzz/work/$t"
  mkdir -p "$work/corpus" "$work/seeds" "$work/artifacts"
  f="$(file_of "$t")"
  case "$t" in
    calibration) cp "$root"/fuzz/seeds/calibration/*.csv "$work/seeds/" ;;
    terrain) cp "$root"/tests/data/terrain/*.csv "$work/seeds/" ;;
    opencv_*)
      ext="${t#opencv_}"
      for s in "$root"/tests/data/opencv/*."$ext" "$root"/tests/data/bad_cli/camera_*/*."$ext"; do
        [[ -f "$s" ]] && cp "$s" "$work/seeds/$(basename "$(dirname "$s")")-$(basename "$s")"
      done ;;
    *)
      for d in "$root/tests/data/good" "$root/data/examples/table1" "$root"/tests/data/bad/*; do
        [[ -f "$d/$f" ]] && cp "$d/$f" "$work/seeds/$(basename "$d").csv"
      done ;;
  esac
  log="$work/fuzz.log"
  # -timeout: a reader that takes 10 s on one small file is a hang finding.
  "$build/fuzz/fuzz_$t" "$work/corpus" "$work/seeds" -max_total_time="$seconds" \
    -dict="$root/fuzz/$([[ $t == opencv_* ]] && echo filestorage || echo csv).dict" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/" >"$log" 2>&1 || true
  execs="$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -1)"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1 | awk '{print $2}')"
  findings="$(find "$work/artifacts" -type f | wc -l)"
  printf '%-14s %8s %12s %6s %s\n' "$t" "$seconds" "${execs:-?}" "${cov:-?}" "$findings"
  if [[ "$findings" -gt 0 ]]; then
    status=1
    find "$work/artifacts" -type f | sed 's/^/    /'
    grep -m1 -E 'CONTRACT VIOLATION|ERROR: (Address|Leak|libFuzzer)|runtime error' "$log" |
      sed 's/^/    /' || true
  fi
done
exit "$status"
