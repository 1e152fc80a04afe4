#!/usr/bin/env bash
# The Simbody backend is a module loaded on demand (docs/engines.md "Simbody"):
# `traction --version` names the module it found; a copy of the command with
# no module in reach reports Simbody as not found and `--engine simbody` fails
# at once, naming where it looked and TRACTION_SIMBODY_PLUGIN; with that
# variable set the copy finds the module again. Exit 77 (skip) without Simbody.
# Run by ctest as: bash simbody_module.sh <traction exe> <source dir> <binary dir>
set -euo pipefail
exe="$1"
src="$2"
v="$("$exe" --version)"
case "$v" in
*"simbody: (not built)"*) echo "built without Simbody"; exit 77 ;;
esac
grep -q "^simbody: .*(module .*traction-simbody.so, loaded on demand)" <<<"$v" || {
  echo "--version does not name the module:"; echo "$v"; exit 1; }
module="$(sed -n 's/^simbody: .*(module \(.*\), loaded on demand)$/\1/p' <<<"$v")"
test -f "$module" || { echo "the module named does not exist: $module"; exit 1; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/traction-simbody.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
cp "$exe" "$tmp/traction"
# A shared-library build finds its libraries by RUNPATH, which the copy keeps.
if [ -e /usr/local/lib/traction/traction-simbody.so ] || [ -e /usr/lib/traction/traction-simbody.so ]; then
  echo "a module is installed system-wide: the not-found case cannot be tested here"; exit 77
fi
v2="$(env -u TRACTION_SIMBODY_PLUGIN "$tmp/traction" --version)"
grep -q "^simbody: .*(its module was not found" <<<"$v2" || { echo "copy: $v2"; exit 1; }
set +e
out="$(cd "$tmp" && env -u TRACTION_SIMBODY_PLUGIN ./traction run --model "$src/models/model1.urdf" \
  --device sitting --angle 10 --engine simbody 2>&1)"
rc=$?
set -e
[ "$rc" -ne 0 ] || { echo "--engine simbody without its module succeeded"; exit 1; }
grep -q "traction-simbody.so was not found (looked for: .*$tmp/lib/traction/traction-simbody.so" <<<"$out" &&
  grep -q "TRACTION_SIMBODY_PLUGIN" <<<"$out" || { echo "unclear error: $out"; exit 1; }
v3="$(TRACTION_SIMBODY_PLUGIN="$module" "$tmp/traction" --version)"
grep -qF "(module $module, loaded on demand)" <<<"$v3" || { echo "with TRACTION_SIMBODY_PLUGIN: $v3"; exit 1; }
# Set, the variable is the only place looked in: a wrong path is an error,
# even where the module is next to the command.
set +e
out="$(TRACTION_SIMBODY_PLUGIN="$tmp/nowhere.so" "$exe" run --model "$src/models/model1.urdf" \
  --device sitting --angle 10 --engine simbody 2>&1)"
rc=$?
set -e
[ "$rc" -ne 0 ] && grep -qF "looked for: $tmp/nowhere.so)" <<<"$out" || { echo "wrong TRACTION_SIMBODY_PLUGIN: $out"; exit 1; }
echo "ok: $module"
