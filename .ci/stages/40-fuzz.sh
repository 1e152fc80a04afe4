#!/usr/bin/env bash
# libFuzzer targets (fuzz/) under ASan + UBSan, from the sanitizer stage's
# build tree (build-san, clang-14), each run for FUZZ_SECONDS (default 30)
# from the shipped files as seeds. Any crash, leak, timeout or sanitizer
# report fails the stage. Longer runs: scripts/fuzz.sh (its own build tree).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
if [ -f build-san/CMakeCache.txt ]; then
  FUZZ_BUILD=build-san FUZZ_CONFIGURE=0 bash scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
else  # run on its own
  FUZZ_BUILD=build-fuzz bash scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
fi
