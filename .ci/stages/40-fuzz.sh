#!/usr/bin/env bash
# libFuzzer targets (fuzz/) built with clang-14 under ASan + UBSan, only the
# layers they need (model, parse, sim, sweep), each run for FUZZ_SECONDS
# (default 30) from the shipped files as seeds. Any crash, leak, timeout or
# sanitizer report fails the stage. Longer runs: scripts/fuzz.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
FUZZ_BUILD=build-fuzz bash scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
