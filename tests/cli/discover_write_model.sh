#!/usr/bin/env bash
# `traction discover --write-model` on synthetic data (ODE, quick protocol,
# 10° and 40°): the written model extends the base, validates strictly, is
# read back and simulated by discover itself (it must reproduce the fit's
# RMSE) and runs with `traction run --model`; the held-out checks and the
# per-value sigmas from the subjects' spread are in the report.
# Run by ctest as: bash discover_write_model.sh <traction exe> <source dir> <binary dir>
set -euo pipefail

exe="$1" src="$2" bin="$3"
work="$(mktemp -d "${TMPDIR:-/tmp}/traction-discover.XXXXXX")"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
has() { grep -qF -- "$2" <<<"$1" || fail "expected '$2' in output of $3:"$'\n'"$1"; }

"$exe" synth --model model1-ch5 --effect posterior_ligaments=0.5 --noise-mm 0 --seed 1 --engine ode \
  --protocol quick --angles 10 40 --out "$work/data.csv" >/dev/null
cp "$src"/models/data/{c2c7_space_change_n3,posterior_consistency_n3,subjects}.csv "$work/"

out="$("$exe" discover --base model1-ch5 --data "$work/data.csv" --noise-from-data --engine ode --protocol quick \
  --effects posterior_ligaments disc_stiffness_scale --max-effects 1 --bootstrap 20 --holdout angle,device \
  --out "$work/report" --write-model "$work/m-test.xml" --name m-test 2>/dev/null)" || fail "discover failed: $out"
has "$out" "named: posterior_ligaments" "discover"
has "$out" "read back and simulated" "discover"

xml="$(cat "$work/m-test.xml")"
has "$xml" '<extends model="model1-ch5"/>' "the written model"
has "$xml" "named (round 1): posterior_ligaments: strength = " "the written model"
has "$xml" "95% profile interval" "the written model"
has "$xml" '<ligament name=' "the written model"

out="$("$exe" validate --strict "$work/m-test.xml" 2>&1)" || fail "the written model does not validate: $out"
out="$("$exe" run --model "$work/m-test.xml" --engine ode --json 2>&1)" || fail "run --model failed: $out"
has "$out" '"model": "m-test"' "run --model"

rep="$(cat "$work/report/report.md")"
has "$rep" "## Held-out checks" "report.md"
has "$rep" "| base + posterior_ligaments |" "report.md"
has "$rep" "per-value sigma from the subjects' spread" "report.md"
has "$rep" "χ²/dof" "report.md"
has "$rep" "## The gap per device, side, segment and angle" "report.md"
js="$(cat "$work/report/summary.json")"
has "$js" '"rmse_leave_one_angle_out_mm"' "summary.json"
has "$js" '"chi2_dof_after"' "summary.json"

# Nothing named: the file is the base (only <extends>).
"$exe" synth --model model1-ch5 --noise-mm 0 --seed 1 --engine ode --protocol quick --angles 10 40 \
  --out "$work/null.csv" >/dev/null
out="$("$exe" discover --base model1-ch5 --data "$work/null.csv" --noise-mm 0.05 --engine ode --protocol quick \
  --effects posterior_ligaments --bootstrap 0 --out "$work/null" --write-model "$work/null.xml" 2>/dev/null)" ||
  fail "discover (null) failed: $out"
has "$(cat "$work/null.xml")" "nothing was named" "the null model"

# --known-noise needs measured sigmas and the held-out rule: a usage error (2) before any simulation.
rc=0
err="$("$exe" discover --base model1-ch5 --data "$work/null.csv" --known-noise --out "$work/kn" 2>&1)" || rc=$?
[ "$rc" -eq 2 ] || fail "discover --known-noise without --noise-from-data: exit $rc, expected 2: $err"
has "$err" "--noise-from-data" "the --known-noise error"
[ ! -e "$work/kn" ] || fail "discover --known-noise wrote $work/kn before refusing"
# --library names a candidate library; an unknown one is a usage error.
rc=0
err="$("$exe" discover --base model1-ch5 --data "$work/null.csv" --library nonsense --out "$work/kn" 2>&1)" || rc=$?
[ "$rc" -eq 2 ] || fail "discover --library nonsense: exit $rc, expected 2: $err"
echo "OK"
