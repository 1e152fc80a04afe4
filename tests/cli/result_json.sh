#!/usr/bin/env bash
# `--json` on the commands that print a result: calibrate, sweep (and sweep
# --list) and synth. Stdout is one JSON object (array for --list) and nothing
# else (progress and messages go to stderr), its fields are the run's (the
# files it names exist, the counts add up), and without --json the output is
# the lines as before. Small runs: one free parameter on 10 values and 3
# evaluations, a two-trial sweep of a 0.1 s protocol, the quick protocol at 30°.
# Run by ctest as: bash result_json.sh <traction exe> <source dir> <binary dir>
set -euo pipefail

exe="$1"
work="$(mktemp -d "${TMPDIR:-/tmp}/traction-result-json.XXXXXX")"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# check NAME CHECK < stdout: all of stdin parses as JSON and the Python
# expression CHECK on `j` holds (`w` is the work directory, `os` imported).
check() {
  python3 -c '
import json, os, sys
name, check, w = sys.argv[1], sys.argv[2], sys.argv[3]
j = json.load(sys.stdin)  # the whole of stdout: no "wrote ..." line, no progress
assert eval("(" + check + "\n)"), f"{name}: check failed: {check}\njson: {json.dumps(j)[:2000]}"
' "$1" "$2" "$work" || fail "$1: see above"
  echo "$1 --json: OK"
}

# calibrate: the fitted value inside its bounds, RMSEs in mm, the files written.
out="$(timeout 600 "$exe" calibrate --model model2 --engine ode --free rotational_scale --devices inclined \
  --angles 30 --max-evals 3 --out "$work/cal" --json 2>"$work/cal.err")" ||
  fail "calibrate --json failed:"$'\n'"$(cat "$work/cal.err")"
check calibrate '
j["model"] == "model2" and j["values_fitted"] == 10 and j["evaluations"] == 3
and [p["name"] for p in j["parameters"]] == ["rotational_scale"]
and j["parameters"][0]["lower"] <= j["parameters"][0]["value"] <= j["parameters"][0]["upper"]
and j["rmse_after_mm"]["overall"] > 0 and "inclined" in j["rmse_before_mm"]
and j["report"] == w + "/cal/report.md" and os.path.isfile(j["report"])
and j["calibration_json"] == w + "/cal/calibration.json" and os.path.isfile(j["calibration_json"])
and j["model_file"] == w + "/cal/model2-calibrated.xml" and os.path.isfile(j["model_file"])
and j["write_model"] is None' <<<"$out"
grep -q "^evaluation   3:" "$work/cal.err" || fail "calibrate --json: no progress on stderr"

# sweep: two trials computed, then both from the earlier run; --list --json the trials.
cat >"$work/grid.json" <<J
{"models": ["model1-ch5"], "devices": ["inclined"], "angles_deg": [10, 30], "engines": ["ode"],
 "protocols": [{"base": "ch45", "name": "tiny", "settle_s": 0.02, "settle_max_s": 0.02, "baseline_window_s": 0.01,
                "measure_window_s": 0.01, "ramp_s": 0.02, "hold_s": 0.02}]}
J
out="$("$exe" sweep "$work/grid.json" --out "$work/sweep" --json 2>"$work/sweep.err")" ||
  fail "sweep --json failed:"$'\n'"$(cat "$work/sweep.err")"
check sweep '
j["trials"] == 2 and j["computed"] == 2 and j["from_earlier_runs"] == 0 and j["failed"] == 0
and j["complete"] and not j["cancelled"] and os.path.isfile(j["results_csv"])
and len(open(j["results_csv"]).read().splitlines()) == 3' <<<"$out"
out="$("$exe" sweep "$work/grid.json" --out "$work/sweep" --json -q 2>/dev/null)" || fail "sweep --json (again) failed"
check "sweep (again)" 'j["trials"] == 2 and j["computed"] == 0 and j["from_earlier_runs"] == 2' <<<"$out"
out="$("$exe" sweep "$work/grid.json" --list --json 2>/dev/null)" || fail "sweep --list --json failed"
check "sweep --list" '
len(j) == 2 and sorted(round(t["angle_deg"], 9) for t in j) == [10, 30]
and all(len(t["key"]) == 16 and t["engine"] == "ode" and t["protocol"] == "tiny" for t in j)
and sorted(t["key"] + ".json" for t in j) == sorted(os.listdir(w + "/sweep/trials"))' <<<"$out"

# synth: the file and its number of values (2 devices x 1 angle x 2 sides x (5 segments + C2-C7)).
out="$("$exe" synth --model model1-ch5 --effect posterior_ligaments=0.5 --noise-mm 0.1 --seed 3 --engine ode \
  --protocol quick --angles 30 --out "$work/data.csv" --json 2>"$work/synth.err")" ||
  fail "synth --json failed:"$'\n'"$(cat "$work/synth.err")"
check synth '
j["data"] == w + "/data.csv" and j["values"] == 24 and j["seed"] == 3 and j["noise_mm"] == 0.1
and j["effects"] == [{"effect": "posterior_ligaments", "values": [0.5]}]
and len(open(j["data"]).read().splitlines()) == 1 + j["values"]' <<<"$out"

# Without --json: the lines as before.
out="$("$exe" synth --model model1-ch5 --noise-mm 0 --seed 1 --engine ode --protocol quick --angles 30 \
  --out "$work/plain.csv" 2>/dev/null)"
[ "$out" = "wrote $work/plain.csv (24 values)" ] || fail "synth without --json printed: $out"
out="$("$exe" sweep "$work/grid.json" --out "$work/sweep" -q 2>/dev/null)"
[ "$(tail -n 1 <<<"$out")" = "wrote $work/sweep/results.csv" ] || fail "sweep without --json printed: $out"
echo "result_json: OK"
