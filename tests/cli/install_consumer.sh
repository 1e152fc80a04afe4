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

# Components: an OPTIONAL one that was not built is reported, not fatal; a REQUIRED one is fatal.
mkdir -p "$work/comp"
cat >"$work/comp/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.22)
project(comp LANGUAGES CXX)
find_package(traction REQUIRED COMPONENTS core OPTIONAL_COMPONENTS nosuchcomponent)
message(STATUS "core_FOUND=${traction_core_FOUND} nosuch_FOUND=${traction_nosuchcomponent_FOUND}")
CM
cmake -S "$work/comp" -B "$work/comp/b1" -DCMAKE_PREFIX_PATH="$prefix" >"$work/comp1.log" 2>&1 \
  || { cat "$work/comp1.log"; echo "OPTIONAL_COMPONENTS: a missing optional component failed find_package"; exit 1; }
grep -q "core_FOUND=TRUE nosuch_FOUND=FALSE" "$work/comp1.log" || { cat "$work/comp1.log"; echo "traction_<c>_FOUND not set"; exit 1; }
sed -i 's/COMPONENTS core OPTIONAL_COMPONENTS nosuchcomponent/COMPONENTS core nosuchcomponent/' "$work/comp/CMakeLists.txt"
if cmake -S "$work/comp" -B "$work/comp/b2" -DCMAKE_PREFIX_PATH="$prefix" >"$work/comp2.log" 2>&1; then
  echo "a missing REQUIRED component did not fail find_package"; exit 1
fi

# pkg-config and the man page.
PKG_CONFIG_PATH="$(ls -d "$prefix"/lib*/pkgconfig | head -1)" pkg-config --exists traction || { echo "no traction.pc"; exit 1; }
inc="$(PKG_CONFIG_PATH="$(ls -d "$prefix"/lib*/pkgconfig | head -1)" pkg-config --variable=includedir traction)"
test -f "$inc/traction/traction.hpp" || { echo "traction.pc: includedir $inc has no traction/traction.hpp"; exit 1; }
if [ -f "$build/traction.1" ]; then test -f "$prefix/share/man/man1/traction.1" || { echo "man page not installed"; exit 1; }; fi

# Relocatable: move the prefix away from where it was installed; the moved
# command finds its models under its own prefix, and searches neither the
# source tree nor the old prefix.
moved="$work/moved"
mv "$prefix" "$moved"
tool="$moved/bin/$(basename "$exe")"
out="$("$tool" describe nosuchmodel 2>&1)" && { echo "describe of a missing model succeeded"; exit 1; }
grep -qF "$moved/share/traction/models" <<<"$out" || { echo "moved tool does not search its prefix: $out"; exit 1; }
if grep -qF "$src_abs/models" <<<"$out"; then echo "installed tool searches the source tree: $out"; exit 1; fi
if grep -qF "$prefix/" <<<"$out"; then echo "installed tool searches the old prefix: $out"; exit 1; fi
# (outputs captured first: grep -q closing the pipe early would fail the command under pipefail)
out="$("$tool" describe model2)"
grep -qF "$moved/share/traction/models/model2.urdf" <<<"$out" \
  || { echo "moved tool did not read model2 from its prefix: $out"; exit 1; }
out="$("$tool" describe inclined --json)"
grep -qF "\"path\": \"$moved/share/traction/models/devices/inclined.xml\"" <<<"$out" \
  || { echo "moved tool did not read the inclined device from its prefix: $out"; exit 1; }
mkdir -p "$work/extra/devices"
sed 's/name="inclined"/name="mydevice"/' "$moved/share/traction/models/devices/inclined.xml" >"$work/extra/devices/mydevice.xml"
out="$(TRACTION_MODEL_PATH="$work/extra" "$tool" describe mydevice)"
grep -q "device mydevice" <<<"$out" || { echo "TRACTION_MODEL_PATH not searched by the moved tool: $out"; exit 1; }
echo "relocated install OK: $moved"

echo "install consumer OK (components: ${components:-none})"
