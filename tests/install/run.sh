#!/usr/bin/env bash
# The install test (tests/install/CMakeLists.txt): installs this build into a temporary
# prefix, checks the installed tree (headers by their include paths, the package files,
# `bin/boresight --version`, no path back into the source or build tree), then
# configures, builds and runs tests/install/consumer against that prefix only. Everything
# lives in one temporary directory, removed at exit.
# usage: run.sh CMAKE BUILD_DIR SOURCE_DIR VERSION [cmake arguments for the consumer...]
set -euo pipefail
cmake=$1 build=$2 source=$3 version=$4
shift 4
tmp=$(mktemp -d "${TMPDIR:-/tmp}/boresight-install-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

fail() {
  echo "install test: $*" >&2
  exit 1
}
# Runs a step quietly; on failure shows its output.
step() {
  local name=$1
  shift
  local start=${EPOCHREALTIME/./}
  "$@" >"$tmp/$name.log" 2>&1 || { cat "$tmp/$name.log" >&2; fail "$name failed: $*"; }
  local ds=$(((${EPOCHREALTIME/./} - start) / 100000))
  times+=("$name $((ds / 10)).$((ds % 10)) s")
}
times=()

step install "$cmake" --install "$build" --prefix "$prefix"
for header in ba/calib/calibrate.h ba/calib/sightings.h ba/model/image_set.h \
              io/image_set_io.h residuals/observation.h; do
  [[ -f "$prefix/include/boresight/$header" ]] || fail "missing include/boresight/$header"
done
[[ -f "$prefix/include/boresight/version.h" ]] || fail "missing include/boresight/version.h"
package=$(echo "$prefix"/lib*/cmake/boresight)
for f in boresightConfig.cmake boresightConfigVersion.cmake boresightTargets.cmake \
         BoresightDependencies.cmake; do
  [[ -f "$package/$f" ]] || fail "missing $package/$f"
done
# The installed package must not point back into the tree it was built from.
if grep -rlF "$source" "$package"; then fail "the installed package names $source"; fi
[[ "$("$prefix/bin/boresight" --version)" == "boresight $version" ]] ||
  fail "bin/boresight --version: expected 'boresight $version'"

step configure "$cmake" -S "$source/tests/install/consumer" -B "$tmp/consumer" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF "$@"
found=$(sed -n 's/^boresight_DIR:PATH=//p' "$tmp/consumer/CMakeCache.txt")
[[ "$found" == "$package" ]] || fail "find_package(boresight) found $found, not $package"
# ccache (when it is the launcher) sees paths below $tmp as relative ones, the same in
# every run: a rerun with unchanged installed headers is a cache hit.
step build env CCACHE_BASEDIR="$tmp" "$cmake" --build "$tmp/consumer"
step run "$tmp/consumer/consumer" "$source/data/examples/table1"
cat "$tmp/run.log"
echo "install test: ${times[*]}"
