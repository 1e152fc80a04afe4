#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan; fuzz/) and runs each
# for SECONDS seconds (default 600) or RUNS inputs, with a seed corpus from the
# shipped files. Findings (crash-*, leak-*, timeout-*) are left in
# $OUT/<target>/. CI runs the same briefly (.ci/stages/40-fuzz.sh).
#   scripts/fuzz.sh [SECONDS] [RUNS]        e.g. scripts/fuzz.sh 0 1000000
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
SECS=${1:-600}
RUNS=${2:--1}
BUILD=${FUZZ_BUILD:-build-fuzz}
OUT=${FUZZ_OUT:-$BUILD/findings}
TARGETS=${FUZZ_TARGETS:-"fuzz_model_reader fuzz_device_reader fuzz_grid_json fuzz_measured_csv"}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# FUZZ_CONFIGURE=0 reuses a build tree configured with -DTRACTION_FUZZ=ON
# elsewhere (CI: the sanitizer stage's, .ci/stages/30-sanitize.sh).
if [ "${FUZZ_CONFIGURE:-1}" != 0 ]; then
  cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DTRACTION_FUZZ=ON \
    -DTRACTION_WITH_BULLET=OFF -DTRACTION_WITH_ODE=OFF -DTRACTION_BUILD_TESTS=OFF \
    -DTRACTION_BUILD_EXAMPLES=OFF -DTRACTION_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
fi
# shellcheck disable=SC2086
cmake --build "$BUILD" -j"${JOBS:-2}" --target $TARGETS

# Seed corpora: the shipped models, devices, data and grids.
seed() {
  local t=$1 d="$BUILD/corpus/$1"
  mkdir -p "$d"
  case $t in
    fuzz_model_reader) cp models/*.urdf models/*.xml "$d"/ ;;
    fuzz_device_reader) cp models/devices/*.xml "$d"/ ;;
    fuzz_measured_csv) cp models/data/*.csv "$d"/ ;;
    fuzz_grid_json) find examples docs tests -name '*.json' -size -64k -exec cp {} "$d"/ \; 2>/dev/null || true
      printf '{"models":"model1","angles_deg":[10,20],"forces_N":148,"protocols":[{"base":"ch45","dt_s":0.01,"hold_s":1}],"engines":"bullet"}' >"$d/grid.json" ;;
  esac
}
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# urdfdom leaks a looped URDF tree inside its own library (see .ci/lsan.supp).
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
status=0
for t in $TARGETS; do
  seed "$t"
  mkdir -p "$OUT/$t"
  dict=()
  case $t in fuzz_model_reader | fuzz_device_reader) dict=(-dict=fuzz/xml.dict) ;; esac
  args=(-max_len=65536 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "-artifact_prefix=$OUT/$t/" "${dict[@]}")
  [ "$SECS" != 0 ] && args+=("-max_total_time=$SECS")
  [ "$RUNS" != -1 ] && args+=("-runs=$RUNS")
  echo "== $t (${SECS}s, runs $RUNS)"
  if ! "$BUILD/fuzz/$t" "${args[@]}" "$BUILD/corpus/$t" 2>"$OUT/$t.log"; then
    status=1
    echo "$t: FINDING, see $OUT/$t.log and $OUT/$t/"
    tail -40 "$OUT/$t.log"
  fi
  grep -E '^stat::number_of_executed_units|^stat::average_exec_per_sec|^Done' "$OUT/$t.log" || true
done
exit $status
