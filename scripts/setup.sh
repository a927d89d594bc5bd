#!/usr/bin/env bash
# Installs everything sampleline needs on a Debian 12 machine, as root. Idempotent and
# non-interactive: packages already present are left alone.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libbullet-dev libeigen3-dev libsundials-dev
  liblcm-dev liblcm-bin liblcm-java libjchart2d-java libglib2.0-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev libboost-dev nlohmann-json3-dev libcpp-httplib-dev
  iproute2 chromium chromium-driver
  clang libclang-rt-14-dev
)
# VTK's own reader checks the particle stage's frames (tests/twin/cli_output_test.cc).
packages+=(python3-vtk9)
# The reference DEM engine (pass_model: liggghts, compare-pass) and MPI sweeps (issue 13):
# LIGGGHTS 3.8 runs as a child process, under mpirun for several ranks (tests/liggghts/);
# coreutils' stdbuf keeps its log line-buffered.
packages+=(liggghts libliggghts-dev openmpi-bin)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# A JDK (javac, jar) for the lcm-spy jar of our types, and Node.js for the web pages: the
# machine image may bring its own; take Debian's only where none is there.
command -v javac >/dev/null 2>&1 || missing+=(default-jdk-headless)
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)

if ((${#missing[@]})); then
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  echo "setup: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

# Front-end packages for the report and dashboard (bundled offline into the pages).
top=$(cd "$(dirname "$0")/.." && pwd)
if [[ -f "$top/web/package.json" ]]; then
  (cd "$top/web" && if [[ -f package-lock.json ]]; then npm ci --no-audit --no-fund --silent; else npm install --no-audit --no-fund --silent; fi)
fi
