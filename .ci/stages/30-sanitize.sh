#!/usr/bin/env bash
# AddressSanitizer + UBSan build of the library, both backends and the
# `traction` command; runs the file-loading, fuzz and validation tests and the
# command-line tests under them.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTRACTION_SANITIZE=ON \
  -DTRACTION_WITH_BULLET=ON -DTRACTION_WITH_ODE=ON -DTRACTION_WITH_SIMBODY=OFF -DTRACTION_WITH_MPI=OFF \
  -DTRACTION_BUILD_TESTS=ON -DTRACTION_BUILD_EXAMPLES=OFF -DTRACTION_BUILD_BENCHMARKS=OFF
cmake --build build-asan -j"${JOBS:-2}" --target traction traction_test_model traction_test_parse
# UBSan only reports by default; make every finding fail the test.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
ctest --test-dir build-asan -R 'Fuzz|ModelIo|Validation|^cli\.' -E 'install_consumer|browser_view' \
  --output-on-failure --no-tests=error -j"${JOBS:-2}"
