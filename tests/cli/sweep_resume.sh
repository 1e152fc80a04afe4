#!/usr/bin/env bash
# traction sweep: --jobs 1 and --jobs 2 give byte-identical result files; a
# sweep killed with SIGKILL part way (and one stopped with SIGINT) and
# restarted ends with exactly the files of an uninterrupted run; a corrupted
# or torn result file is detected and recomputed.
# Usage: sweep_resume.sh TRACTION_EXE SOURCE_DIR BINARY_DIR
set -u
T=$1
W=$(mktemp -d "${3:-/tmp}/sweep_resume.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# Which engines this build has: a one-trial grid of a few steps on each.
engines=()
for e in bullet ode; do
  cat > "$W/probe.json" <<J
{"engines": ["$e"], "protocols": [{"base": "ch45", "name": "probe", "settle_s": 0.02, "settle_max_s": 0.02, "baseline_window_s": 0.01,
 "measure_window_s": 0.01, "ramp_s": 0.02, "hold_s": 0.02}]}
J
  "$T" sweep "$W/probe.json" --out "$W/probe_$e" -q > /dev/null 2>&1 && engines+=("\"$e\"")
done
[ ${#engines[@]} -gt 0 ] || fail "no engine runs"
list=$(IFS=,; echo "${engines[*]}")

# 2 devices x 3 angles x engines of a short protocol (2 s simulated).
cat > "$W/grid.json" <<J
{
  "description": "sweep_resume.sh",
  "models": ["model2"],
  "devices": ["inclined", "sitting"],
  "angles_deg": [10, 25, 40],
  "forces_N": [148],
  "engines": [$list],
  "protocols": [{"base": "ch45", "name": "short", "settle_s": 0.5, "settle_max_s": 0.5, "baseline_window_s": 0.1,
                 "measure_window_s": 0.1, "ramp_s": 1.0, "hold_s": 0.5}]
}
J
n=$(( 6 * ${#engines[@]} ))

same() {  # the result files of two directories are byte-identical
  diff -r -q -x timing.csv -x .lock "$1" "$2" > /dev/null || { diff -r -x timing.csv -x .lock "$1" "$2" | head -20 >&2; fail "$3"; }
}

# Reference: uninterrupted, one job.
"$T" sweep "$W/grid.json" --jobs 1 --out "$W/ref" -q > "$W/ref.out" 2>&1 || { cat "$W/ref.out"; fail "reference sweep"; }
[ "$(ls "$W/ref/trials" | wc -l)" -eq "$n" ] || fail "expected $n result files"
[ "$(wc -l < "$W/ref/results.csv")" -eq $((n + 1)) ] || fail "results.csv should have $n rows"
grep -q '"checksum": "fnv1a64:' "$W/ref/trials/"*.json || fail "no checksum in the result files"
grep -q wall "$W/ref/trials/"*.json && fail "wall time in a result file"

# Two jobs: byte-identical.
"$T" sweep "$W/grid.json" --jobs 2 --out "$W/two" -q > /dev/null 2>&1 || fail "two-job sweep"
same "$W/ref" "$W/two" "--jobs 2 differs from --jobs 1"
echo "ok: --jobs 1 and --jobs 2 byte-identical ($n trials)"

# Killed with SIGKILL after two trials are done, then restarted.
"$T" sweep "$W/grid.json" --jobs 2 --out "$W/killed" -q > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1200); do
  [ "$(ls "$W/killed/trials" 2>/dev/null | grep -c '\.json$')" -ge 2 ] && break
  sleep 0.05
done
kill -KILL "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
done_before=$(ls "$W/killed/trials" | grep -c '\.json$')
[ -e "$W/killed/results.csv" ] && fail "the killed sweep finished before it was killed (grid too small?)"
[ "$done_before" -lt "$n" ] || fail "all trials were done before the kill"
"$T" sweep "$W/grid.json" --jobs 2 --out "$W/killed" > "$W/resume.out" 2>&1 || { cat "$W/resume.out"; fail "resume"; }
grep -q "$done_before from earlier runs" "$W/resume.out" || { cat "$W/resume.out"; fail "the restart did not skip the $done_before done trials"; }
ls "$W/killed/trials" | grep -q '\.tmp\.' && fail "temporary files left behind"
same "$W/ref" "$W/killed" "killed + restarted differs from uninterrupted"
echo "ok: killed (SIGKILL) after $done_before of $n trials, restarted: byte-identical"

# Stopped with SIGINT (Ctrl-C): exit 130, then restarted.
"$T" sweep "$W/grid.json" --jobs 2 --out "$W/int" -q > /dev/null 2>"$W/int.err" &
pid=$!
for _ in $(seq 1 1200); do
  [ "$(ls "$W/int/trials" 2>/dev/null | grep -c '\.json$')" -ge 1 ] && break
  sleep 0.05
done
kill -INT "$pid"
wait "$pid"
rc=$?
[ -e "$W/int/results.csv" ] || { [ "$rc" -eq 130 ] || fail "SIGINT: exit code $rc, expected 130"; grep -q "run the same command again" "$W/int.err" || fail "SIGINT: no resume hint"; }
"$T" sweep "$W/grid.json" --jobs 1 --out "$W/int" -q > /dev/null 2>&1 || fail "resume after SIGINT"
same "$W/ref" "$W/int" "interrupted (SIGINT) + restarted differs"
echo "ok: SIGINT (exit $rc), restarted: byte-identical"

# Corrupted files: one torn (half), one with a changed digit, one empty.
files=("$W/killed/trials/"*.json)
head -c 300 "${files[0]}" > "$W/x" && mv "$W/x" "${files[0]}"
python3 - "${files[1]}" <<'P'
import sys
p = sys.argv[1]; s = open(p).read()
i = s.index('_mm": ') + 7
s = s[:i] + ('1' if s[i] != '1' else '2') + s[i + 1:]
open(p, 'w').write(s)
P
: > "${files[2]}"
cmp -s "${files[1]}" "$W/ref/trials/$(basename "${files[1]}")" && fail "test bug: file 1 not changed"
"$T" sweep "$W/grid.json" --jobs 2 --out "$W/killed" > "$W/corrupt.out" 2>&1 || { cat "$W/corrupt.out"; fail "sweep over corrupted files"; }
[ "$(grep -c 'result file is invalid' "$W/corrupt.out")" -eq 3 ] || { cat "$W/corrupt.out"; fail "expected 3 invalid files reported"; }
grep -q "3 computed" "$W/corrupt.out" || { cat "$W/corrupt.out"; fail "expected 3 recomputed"; }
same "$W/ref" "$W/killed" "recomputed corrupted files differ"
echo "ok: 3 corrupted result files detected and recomputed: byte-identical"

# A bad grid file is refused with a message naming the field.
echo '{"angels_deg": [10]}' > "$W/bad.json"
"$T" sweep "$W/bad.json" --out "$W/bad" > "$W/bad.out" 2>&1 && fail "bad grid accepted"
grep -q "angels_deg" "$W/bad.out" || { cat "$W/bad.out"; fail "message does not name the field"; }
echo "ok: bad grid refused"
