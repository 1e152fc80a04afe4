#!/usr/bin/env bash
# TRACTION_SHARED_LIBS=ON (registered only then; CI stage 30-sanitize builds
# so): the traction command loads the traction layers as shared libraries
# named with the SOVERSION, each library's SONAME carries it and its file the
# full version, they are the build tree's own, and the command runs: --version,
# and one trial on each engine it was built with (the backends register
# themselves from their own shared libraries).
# Run by ctest as: bash shared_libs.sh <traction exe> <source dir> <binary dir>,
# with TRACTION_SOVERSION (e.g. 0.1) and TRACTION_VERSION (0.1.0) from CMake.
set -euo pipefail

exe="$1" bin="$3"
so="${TRACTION_SOVERSION:?TRACTION_SOVERSION not set (the test is registered by tests/CMakeLists.txt)}"
version="${TRACTION_VERSION:?TRACTION_VERSION not set}"
build="$(cd "$bin/.." && pwd -P)"
fail() { echo "FAIL: $*" >&2; exit 1; }
err="$(mktemp "${TMPDIR:-/tmp}/traction-shared-libs.XXXXXX")"  # a run's stderr (its progress line)
trap 'rm -f "$err"' EXIT

# 1. The executable's direct NEEDED entries name libtraction_*.so.SOVERSION.
needed="$(readelf -d "$exe" | sed -n 's/.*(NEEDED).*\[\(libtraction_[a-z_]*\.so[^]]*\)\].*/\1/p')"
[ -n "$needed" ] || fail "$exe needs no libtraction_*.so (a static build?):"$'\n'"$(readelf -d "$exe")"
for lib in $needed; do
  [[ $lib =~ ^libtraction_[a-z_]+\.so\.${so//./\\.}$ ]] || fail "$exe needs '$lib', not named with SOVERSION $so"
done

# 2. Every traction library the loader resolves (directly or not): from this
#    build tree, SONAME libtraction_X.so.SOVERSION, the file libtraction_X.so.VERSION.
resolved="$(ldd "$exe" | awk '$1 ~ /^libtraction_/ {print $1, $3}')"
for layer in model mechanics parse sim sweep analysis backends report studies; do
  grep -q "^libtraction_$layer\.so\.$so " <<<"$resolved" ||
    fail "libtraction_$layer.so.$so is not loaded by $exe:"$'\n'"$(ldd "$exe")"
done
while read -r name path; do
  [ -f "$path" ] || fail "$name does not resolve (ldd: '$path')"
  real="$(readlink -f "$path")"
  case "$real" in "$build"/*) ;; *) fail "$name resolves to $real, outside the build tree $build" ;; esac
  [ "$(basename "$real")" = "${name%.so.*}.so.$version" ] || fail "$name is the file $real, not ${name%.so.*}.so.$version"
  soname="$(readelf -d "$real" | sed -n 's/.*(SONAME).*\[\(.*\)\].*/\1/p')"
  [ "$soname" = "$name" ] || fail "$real has SONAME '$soname', expected $name"
done <<<"$resolved"
n=$(wc -l <<<"$resolved")

# 3. The command runs with them.
out="$("$exe" --version)" || fail "traction --version failed: $out"
grep -qx "traction $version" <<<"$(head -1 <<<"$out")" || fail "traction --version printed:"$'\n'"$out"
engines="$(sed -n 's/^\(bullet\|ode\): .*/\1/p' <<<"$out")"
[ -n "$engines" ] || fail "traction --version lists no engine:"$'\n'"$out"
for e in $engines; do
  js="$("$exe" run --model model1 --device inclined --angle 30 --force 148 --engine "$e" --json 2>"$err")" ||
    fail "run --engine $e failed:"$'\n'"$(cat "$err")"
  python3 -c 'import json, sys; j = json.load(sys.stdin); assert j["engine"] == sys.argv[1] and j["c2c7"]["posterior_mm"] > 0, j' \
    "$e" <<<"$js" || fail "run --engine $e --json: unexpected output:"$'\n'"${js:0:2000}"
done
echo "shared_libs: OK ($n traction libraries, SOVERSION $so; ran on: $(echo $engines))"
