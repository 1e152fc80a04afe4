#!/usr/bin/env bash
# The trial page (`traction view`) in headless Chromium: tests/cli/browser_view.sh
# on the Release build of stage 20. There ctest may skip it (exit 77) when
# Chromium is missing; here it must run. About 1 min on 2 cores.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
command -v chromium >/dev/null || { echo "chromium is not installed (scripts/debian-packages.txt)" >&2; exit 1; }
bash tests/cli/browser_view.sh build/traction . build/tests
