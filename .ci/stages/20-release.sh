#!/usr/bin/env bash
# Release build with every optional part (.ci/cmake-options), warnings as
# errors, and every ctest test (the README's test command).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
cmake -S . -B build $(grep -v '^#' .ci/cmake-options)
cmake --build build -j"${JOBS:-2}"
ctest --test-dir build --output-on-failure -j"${JOBS:-2}"
