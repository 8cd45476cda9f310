#!/usr/bin/env bash
# Installs the Debian packages survplan needs, only those that are missing. Safe to run again.
set -euo pipefail
packages=(
  build-essential cmake
  libeigen3-dev libfmt-dev libcli11-dev nlohmann-json3-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libglpk-dev coinor-libclp-dev coinor-libipopt-dev libgeographiclib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib python3-numpy ompl-demos
  clang-14 libclang-rt-14-dev
  pybind11-dev python3-dev python3-pytest
  slurmctld slurmd slurm-client munge
  # The outside oracles of the field tests (tests/field_oracles_test.sh) and the geoid of mean sea level
  # (geodesy/geoid.hpp: PROJ's EGM96 grid in proj-data)
  gdal-bin geographiclib-tools libxml2-utils proj-bin proj-data
  # The reference of `survplan summary`'s statistics (tests/statistics_oracle_test.py), and the browser the report's
  # test opens it in (tests/report_browser_test.js)
  python3-scipy chromium
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} packages present"
fi
# Node.js and npm for the field oracles: the machine's own where it has them (this kind of machine ships Node.js 20
# with its npm), else Debian's.
if ! command -v npm > /dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends nodejs npm
fi
# The npm packages of the field oracles and of the report's browser test (puppeteer-core drives Debian's chromium),
# at the versions of their lock file (from the npm registry).
oracles="$(cd "$(dirname "$0")/.." && pwd)/tests/oracles"
if [ ! -d "$oracles/node_modules/@mapbox/geojsonhint" ] || [ ! -d "$oracles/node_modules/@placemarkio/check-geojson" ] ||
   [ ! -d "$oracles/node_modules/puppeteer-core" ]; then
  echo "setup: installing the npm packages of tests/oracles"
  (cd "$oracles" && npm ci --no-audit --no-fund --loglevel=error)
fi
