#!/usr/bin/env bash
# Issue 14's command-line reproducers: every bad value is refused before
# anything runs or is written, with a message naming the value and the
# accepted range; option values are usage errors (exit 2), bad files
# failures (exit 1). Run by ctest as: bash hostile_input.sh <traction exe> <source dir> <binary dir>
set -uo pipefail

exe="$1" src="$2"
work="$(mktemp -d "${TMPDIR:-/tmp}/traction-hostile.XXXXXX")"
trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT
# shellcheck source=lib/expect.sh
. "$(dirname "${BASH_SOURCE[0]}")/lib/expect.sh"

# 3. --dt: every absurd value is a usage error naming it and the range.
for v in 0 -1 nan inf 1e-300 1e9; do
  expect 2 "accepted range [1e-06, 0.1] s" run --model model1 --dt "$v" --out "$work/dt"
done
[ ! -e "$work/dt" ] || fail "run --dt wrote $work/dt"

# 10. Numbers are decimal numbers, whole numbers are whole, ranges hold.
expect 2 "'0x94' is not a decimal number" run --model model1 --force 0x94
expect 2 "'' is not a decimal number" run --model model1 --force ""
printf '{"models": "model1"}\n' >"$work/jobs.json"  # an existing grid: the option is what is wrong
expect 2 "outside the accepted range [0, 1024]" sweep "$work/jobs.json" --jobs -1
expect 2 "outside the accepted range [1e-06, 1e+06]" run --model model1 --scale axial=1e-308
expect 2 "traction angle" run --model model1 --angle 1e9

# 2, 6. Absurd model values are refused at load, before the run.
printf '<traction version="1" name="x"><extends model="model1"/><joint name="C56" anchor_shift="1e300 0 mm"/></traction>\n' >"$work/shift.xml"
expect 1 "shift.xml:1: error: joint 'C56': attribute 'anchor_shift' (anchor shift)" run --model "$work/shift.xml" --engine ode --out "$work/shift-out"
[ ! -e "$work/shift-out" ] || fail "run wrote outputs for an invalid model"
expect 1 "is outside the accepted range" validate "$work/shift.xml"

# 7. <set> without a unit.
printf '<traction version="1" name="x"><extends model="model2"/><set name="C45.axial.k_neg" value="700"/></traction>\n' >"$work/set.xml"
expect 1 "has no unit; expected a linear stiffness" validate "$work/set.xml"

# 8. A second root element, even with --strict.
{ cat "$work/set.xml" | sed 's/value="700"/value="700 N\/mm"/'; echo '<traction version="1" name="y"/>'; } >"$work/roots.xml"
expect 1 "a second root element" validate --strict "$work/roots.xml"

# 5. Invalid UTF-8 in a name is refused by validate (not after a run).
printf '<traction version="1" name="x\xff"><extends model="model1"/></traction>\n' >"$work/utf8.xml"
expect 1 "not valid UTF-8" validate "$work/utf8.xml"
expect 1 "not valid UTF-8" run --model "$work/utf8.xml" --json

# 5. --out that cannot be written: refused before the run.
touch "$work/file"
expect 1 "is not a directory" run --model model1 --out "$work/file"

# 3, 8. Sweep grids: absurd protocols and duplicate keys are refused at load.
for p in '"dt_s": 1e-300' '"ramp_s": -10' '"hold_s": 1e300' '"base": "intermittent", "cycles": 1e20'; do
  printf '{"models": "model1", "angles_deg": 20, "forces_N": 148, "engines": "bullet", "protocols": [{%s}]}\n' "$p" >"$work/grid.json"
  expect 1 "protocol" sweep "$work/grid.json" --out "$work/sweep"
done
[ ! -e "$work/sweep/trials" ] || [ -z "$(ls "$work/sweep/trials")" ] || fail "a bad grid left records"
printf '{"models": "model1", "angles_deg": 20, "angles_deg": 30, "forces_N": 148}\n' >"$work/dup.json"
expect 1 "key 'angles_deg' appears twice" sweep "$work/dup.json" --out "$work/sweep"

# 9. Measured data: a conflicting duplicate and 1e300 are refused.
printf 'position,side,segment,angle_deg,change_mm\ninclined,anterior,C23,10,-0.33\ninclined,anterior,C23,10,40\n' >"$work/dup.csv"
expect 1 "dup.csv:3" study experiment --data "$work/dup.csv" --out "$work/exp"
printf 'position,side,segment,angle_deg,change_mm\ninclined,anterior,C23,10,1e300\n' >"$work/big.csv"
expect 1 "outside the accepted range" calibrate --data "$work/big.csv" --out "$work/cal"
printf 'position,side,segment,angle_deg,change_mm\nnowhere,anterior,C23,10,1\n' >"$work/pos.csv"
expect 1 "nothing to compare" study experiment --data "$work/pos.csv" --out "$work/exp"
[ ! -e "$work/exp" ] || fail "study experiment wrote a report for bad data"
echo "hostile_input: OK"
