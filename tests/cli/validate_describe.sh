#!/usr/bin/env bash
# `traction validate` and `traction describe` on the shipped files and on a
# broken copy. Run by ctest as: bash validate_describe.sh <traction exe> <source dir> <binary dir>
set -euo pipefail

exe="$1" src="$2" bin="$3"
work="$(mktemp -d "${TMPDIR:-/tmp}/traction-validate.XXXXXX")"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
has() { grep -qF -- "$2" <<<"$1" || fail "expected '$2' in output of $3:"$'\n'"$1"; }

# 1. Every shipped model and device validates, strictly.
out="$("$exe" validate --strict "$src"/models/*.urdf "$src"/models/*.xml "$src"/models/devices/*.xml 2>&1)" ||
  fail "shipped files do not validate:"$'\n'"$out"
n=$(ls "$src"/models/*.urdf "$src"/models/*.xml "$src"/models/devices/*.xml | wc -l)
has "$out" "$n file(s) OK" "validate"

# 2. A negative compression stiffness: non-zero exit, file:line and the element.
bad="$work/model2-negative.urdf"
sed 's|k_neg="784.6 N/mm"|k_neg="-784.6 N/mm"|' "$src/models/model2.urdf" >"$bad"
line=$(grep -n 'k_neg="-784.6 N/mm"' "$bad" | cut -d: -f1)
if out="$("$exe" validate "$bad" 2>&1)"; then fail "validate accepted $bad"; fi
has "$out" "$bad:$line: error: joint 'C45': dof 'axial': compression stiffness (k_neg) must be > 0, got -784.6 N/mm" "validate (bad)"
has "$out" "1 of 1 file(s) have errors" "validate (bad)"

# 3. A missing file and a malformed one are errors too, each reported.
printf '<robot name="x">\n  <link name="a">\n</robot>\n' >"$work/broken.urdf"
if out="$("$exe" validate "$work/broken.urdf" "$work/none.urdf" 2>&1)"; then fail "validate accepted broken files"; fi
has "$out" "$work/broken.urdf:2: error: malformed XML" "validate (broken)"
has "$out" "$work/none.urdf: error: no such file" "validate (missing)"

# 4. describe model2: C23..C67 with shear, axial and theta laws and the ligament; C01, C12 theta only.
out="$("$exe" describe model2)"
for j in C23 C34 C45 C56 C67; do
  block="$(awk -v j="  $j (" 'index($0, j) == 1 {p = 1; print; next} p && /^  [^ ]/ {p = 0} p' <<<"$out")"
  has "$block" "DOFs: shear, axial, theta" "describe model2 $j"
  has "$block" "shear: spring, bilinear: k+ 62 N/mm" "describe model2 $j"
  has "$block" "axial: spring, bilinear" "describe model2 $j"
  has "$block" "theta: spring, curve:" "describe model2 $j"
  has "$block" "ligament $j: tension-only" "describe model2 $j"
  has "$out" "  $j: C${j:1:1} " "describe model2 ligaments"
done
has "$out" "tension-only: k 68.805 N/mm" "describe model2"
for j in C01 C12; do
  block="$(awk -v j="  $j (" 'index($0, j) == 1 {p = 1; print; next} p && /^  [^ ]/ {p = 0} p' <<<"$out")"
  has "$block" "DOFs: theta; locked: shear, axial" "describe model2 $j"
  has "$block" "theta: spring, curve:" "describe model2 $j"
done
for s in bodies joints ligaments sensors contacts halter parameters; do has "$out" "$s" "describe model2"; done
has "$out" "C0: 4.69 kg, I 469 361.2 349.5 kg.cm2, CoM (-130.0, 1300.0) mm" "describe model2"
has "$out" "rotational_scale = 10" "describe model2"
has "$out" "4.000 / 4.000 mm" "describe model2"

# 5. describe model1: C0-C2 welded, two DOFs (axial, theta) per spine joint.
out="$("$exe" describe "$src/models/model1.urdf")"
has "$out" "C01 (fixed, group fixed): C1 -> C0, welded (fixed joint)" "describe model1"
has "$out" "C12 (fixed, group fixed): C2 -> C1, welded (fixed joint)" "describe model1"
[ "$(grep -c 'DOFs: axial, theta; locked: shear' <<<"$out")" = 5 ] || fail "model1: expected 5 spine joints with axial, theta:"$'\n'"$out"
has "$out" "theta: spring, linear: k 1.5 Nm/deg" "describe model1"
has "$out" "ligaments (0)" "describe model1"

# 6. describe a device by name.
out="$("$exe" describe inclined)"
has "$out" "device inclined" "describe inclined"
has "$out" "backrest" "describe inclined"
echo "validate_describe: OK"
