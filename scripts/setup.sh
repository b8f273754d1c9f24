#!/usr/bin/env bash
# Install what is missing (Debian 12), configure and build isotune in ./build.
# Usage: scripts/setup.sh            (release build, warnings as errors)
set -euo pipefail
cd "$(dirname "$0")/.."

PKGS=(meson ninja-build pkg-config gcc libc6-dev liblapack-dev liblapacke-dev
      libyaml-dev libjson-c-dev libnlopt-dev coinor-libipopt-dev python3
      libopenmpi-dev openmpi-bin gnuplot-nox python3-numpy python3-scipy python3-yaml)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [ ! -f build/build.ninja ]; then
  meson setup build -Dbuildtype=release -Dwerror=true >/dev/null
fi
ninja -C build
