#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install the build dependencies,
# build traction (Release, both engines) and run the positions study (inclined
# vs sitting, 10–40°, 148 N, against the radiographs) on the default engine.
# Writes results/positions/report.md. Usage: bash scripts/main-job.sh [extra study options]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends $(grep -v '^#' scripts/debian-packages.txt)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"${JOBS:-2}" --target traction
build/traction study positions --out results/positions "$@"
echo "report: results/positions/report.md"
