#!/usr/bin/env bash
# Installs the Debian packages boresight builds against. Idempotent: quiet and fast when
# everything is present; needs root (or sudo) only when something is missing.
set -euo pipefail
pkgs=(cmake g++ make pkg-config libceres-dev libsuitesparse-dev libeigen3-dev
      libgeographiclib-dev libgoogle-glog-dev libgflags-dev libgtest-dev libgmock-dev
      libbenchmark-dev liberfa-dev libfccp-dev libyaml-cpp-dev nlohmann-json3-dev
      gnuplot-nox libgdal-dev libproj-dev proj-data gdal-bin proj-bin)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -eq 0 ]; then sudo=""
elif command -v sudo >/dev/null 2>&1; then sudo="sudo"
else
  echo "install-deps: missing packages (${missing[*]}) and not root; run as root:" >&2
  echo "  apt-get install -y ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
