#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then configures, builds and
# runs tests/install_consumer against that prefix only.
# Run by ctest as: bash install_consumer.sh <traction exe> <source dir> <binary dir>
# (<binary dir> is the build's tests/ directory; its parent is the build tree).
set -euo pipefail

exe="$1" src="$2" bin="$3"
jobs="${JOBS:-2}"
work="$(mktemp -d "${TMPDIR:-/tmp}/traction-consumer.XXXXXX")"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

build="$(cd "$bin/.." && pwd)"
components=""
src_abs="$(cd "$src" && pwd)"
if [ -f "$build/CMakeCache.txt" ] && grep -qxF "CMAKE_HOME_DIRECTORY:INTERNAL=$src_abs" "$build/CMakeCache.txt"; then
  # The build tree that ran this test: install it as it is.
  echo "installing build tree $build"
  cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; exit 1; }
  grep -q '^TRACTION_WITH_BULLET:BOOL=ON' "$build/CMakeCache.txt" && components="$components;bullet"
  grep -q '^TRACTION_WITH_ODE:BOOL=ON' "$build/CMakeCache.txt" && components="$components;ode"
else
  # No build tree to derive: a fresh minimal build (no backends, tests, examples).
  echo "no build tree above $bin; building a minimal traction in $work/build"
  cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
    -DTRACTION_WITH_BULLET=OFF -DTRACTION_WITH_ODE=OFF \
    -DTRACTION_BUILD_TESTS=OFF -DTRACTION_BUILD_EXAMPLES=OFF >"$work/configure.log" \
    || { cat "$work/configure.log"; exit 1; }
  cmake --build "$work/build" -j"$jobs"
  cmake --install "$work/build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; exit 1; }
fi
components="${components#;}"

# What a user gets: headers, the CMake package and the command.
test -f "$prefix/include/traction/model/force_laws.hpp" || { echo "headers not installed"; exit 1; }
ls "$prefix"/lib*/cmake/traction/tractionConfig.cmake >/dev/null || { echo "CMake package not installed"; exit 1; }
installed_exe="$prefix/bin/$(basename "$exe")"
test -x "$installed_exe" || { echo "$(basename "$exe") not installed in $prefix/bin"; exit 1; }
"$installed_exe" --help >/dev/null

# The consumer sees only the install prefix (not the source or build tree).
cmake -S "$src/tests/install_consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DTRACTION_CONSUMER_COMPONENTS="$components" >"$work/consumer-configure.log" \
  || { cat "$work/consumer-configure.log"; exit 1; }
grep -qF "traction_DIR:PATH=$prefix/" "$work/consumer/CMakeCache.txt" \
  || { echo "consumer did not find traction in $prefix"; grep traction_DIR "$work/consumer/CMakeCache.txt"; exit 1; }
cmake --build "$work/consumer" -j"$jobs"
out="$("$work/consumer/consumer")" || { echo "$out"; echo "consumer failed"; exit 1; }
echo "$out"
grep -q '^force -3 N$' <<<"$out"
echo "install consumer OK (components: ${components:-none})"
