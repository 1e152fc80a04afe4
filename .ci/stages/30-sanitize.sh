#!/usr/bin/env bash
# One AddressSanitizer + UBSan build (clang-14, -O1 with line tables, the
# flags OSS-Fuzz uses) of the library, both backends, the `traction` command,
# the loader tests and the libFuzzer targets: this stage runs the file-loading,
# fuzz and validation tests and the command-line tests under the sanitizers,
# and stage 40-fuzz runs the fuzz targets from the same tree (one sanitized
# build instead of two: docs/performance.md "CI stages"). The tree builds the
# libraries shared (TRACTION_SHARED_LIBS, with their SOVERSION), so the option
# is built and tested too: cli.shared_libs (tests/cli/shared_libs.sh) checks
# the command's NEEDED libraries, their SONAMEs, and that it runs.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
cmake -S . -B build-san -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DTRACTION_FUZZ=ON \
  -DTRACTION_WITH_BULLET=ON -DTRACTION_WITH_ODE=ON -DTRACTION_WITH_SIMBODY=OFF -DTRACTION_WITH_MPI=OFF \
  -DTRACTION_BUILD_TESTS=ON -DTRACTION_BUILD_EXAMPLES=OFF -DTRACTION_BUILD_BENCHMARKS=OFF \
  -DTRACTION_SHARED_LIBS=ON
cmake --build build-san -j"${JOBS:-2}" --target traction traction_test_model traction_test_parse \
  fuzz_model_reader fuzz_device_reader fuzz_grid_json fuzz_measured_csv
# UBSan only reports by default; make every finding fail the test.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
ctest --test-dir build-san -R 'Fuzz|ModelIo|Validation|^cli\.' -E 'install_consumer|browser_view' \
  --output-on-failure --no-tests=error -j"${JOBS:-2}"
