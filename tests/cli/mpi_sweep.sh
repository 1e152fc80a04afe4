#!/usr/bin/env bash
# traction-mpi sweep (docs/cluster.md) under `mpirun -n 3 --oversubscribe`:
# byte-identical result files to a one-machine `traction sweep --jobs 2`; the
# whole MPI job killed with SIGKILL mid-sweep and restarted ends with exactly
# those files, recomputing nothing that was done; a rank killed mid-trial
# ends the job with an error (no hang), and a restart completes.
# Skipped (exit 77) when the build has no traction-mpi or there is no mpirun.
# Usage: mpi_sweep.sh TRACTION_EXE SOURCE_DIR BINARY_DIR
set -u
T=$1
TM="$(dirname "$T")/traction-mpi"
[ -x "$TM" ] || { echo "skip: no traction-mpi in this build (-DTRACTION_WITH_MPI=ON)"; exit 77; }
command -v mpirun > /dev/null || { echo "skip: no mpirun"; exit 77; }
MPIRUN=(mpirun --oversubscribe -n 3)
[ "$(id -u)" -eq 0 ] && MPIRUN+=(--allow-run-as-root)
W=$(mktemp -d "${3:-/tmp}/mpi_sweep.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# Which engines this build has (a one-trial probe each).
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

# 2 devices x 4 angles x engines of a short protocol (2 s simulated).
cat > "$W/grid.json" <<J
{
  "description": "mpi_sweep.sh",
  "models": ["model2"],
  "devices": ["inclined", "sitting"],
  "angles_deg": [10, 20, 30, 40],
  "engines": [$list],
  "protocols": [{"base": "ch45", "name": "short", "settle_s": 0.5, "settle_max_s": 0.5, "baseline_window_s": 0.1,
                 "measure_window_s": 0.1, "ramp_s": 1.0, "hold_s": 0.5}]
}
J
n=$(( 8 * ${#engines[@]} ))
same() {  # the result files of two directories are byte-identical
  diff -r -q -x timing.csv -x .lock "$1" "$2" > /dev/null || { diff -r -x timing.csv -x .lock "$1" "$2" | head -20 >&2; fail "$3"; }
}
count() { ls "$1/trials" 2>/dev/null | grep -c '\.json$'; }
ranks_of() {  # the rank processes of an mpirun (its children, on one machine)
  pgrep -P "$1"
}

"$T" sweep "$W/grid.json" --jobs 2 --out "$W/ref" -q > "$W/ref.out" 2>&1 || { cat "$W/ref.out"; fail "reference sweep"; }
[ "$(count "$W/ref")" -eq "$n" ] || fail "expected $n result files"

# 1. mpirun -n 3: byte-identical to --jobs 2.
timeout 300 "${MPIRUN[@]}" "$TM" sweep "$W/grid.json" --jobs 1 --out "$W/mpi" > "$W/mpi.out" 2>&1 || { cat "$W/mpi.out"; fail "mpirun sweep"; }
grep -q "^$n trials: $n computed" "$W/mpi.out" || { cat "$W/mpi.out"; fail "expected one summary line from rank 0"; }
[ "$(grep -c 'trials:' "$W/mpi.out")" -eq 1 ] || { cat "$W/mpi.out"; fail "the other ranks printed too"; }
same "$W/ref" "$W/mpi" "mpirun -n 3 differs from --jobs 2"
[ "$(wc -l < "$W/mpi/timing.csv")" -eq $((n + 1)) ] || fail "timing.csv should have $n lines"
echo "ok: mpirun -n 3 traction-mpi sweep: byte-identical to traction sweep --jobs 2 ($n trials)"

# The kill tests (2 and 3) run a grid of longer trials (25.5 s simulated, about
# 0.3-1 s of wall each), so that the job is still working when it is killed:
# with the short grid's trials (milliseconds) every trial could be done by
# then, and the job finish anyway.
sed -e 's/"ramp_s": 1.0, "hold_s": 0.5/"ramp_s": 20.0, "hold_s": 5.0/' -e 's/"name": "short"/"name": "long"/' \
  "$W/grid.json" > "$W/grid3.json"
grep -q '"ramp_s": 20.0' "$W/grid3.json" || fail "could not make the longer grid"
"$T" sweep "$W/grid3.json" --jobs 2 --out "$W/ref3" -q > "$W/ref3.out" 2>&1 || { cat "$W/ref3.out"; fail "reference sweep (long)"; }

# 2. The whole job killed with SIGKILL (mpirun and every rank) after 3 trials, then restarted.
"${MPIRUN[@]}" "$TM" sweep "$W/grid3.json" --jobs 1 --out "$W/killed" -q > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 2400); do [ "$(count "$W/killed")" -ge 3 ] && break; sleep 0.05; done
kill -KILL $(ranks_of "$pid") "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
sleep 0.5
done_before=$(count "$W/killed")
[ -e "$W/killed/results.csv" ] && fail "the killed sweep finished before it was killed (grid too small?)"
[ "$done_before" -lt "$n" ] || fail "all trials were done before the kill"
timeout 300 "${MPIRUN[@]}" "$TM" sweep "$W/grid3.json" --jobs 1 --out "$W/killed" > "$W/resume.out" 2>&1 || { cat "$W/resume.out"; fail "restart after kill -9"; }
grep -q "$((n - done_before)) computed, $done_before from earlier runs" "$W/resume.out" || { cat "$W/resume.out"; fail "the restart did not skip exactly the $done_before done trials"; }
ls "$W/killed/trials" | grep -q '\.tmp\.' && fail "temporary files left behind"
same "$W/ref3" "$W/killed" "killed + restarted differs from the one-machine sweep"
echo "ok: MPI job killed (SIGKILL) after $done_before of $n trials, restarted: $((n - done_before)) computed, byte-identical"

# 3. One rank (1) killed mid-trial: the job ends with an error, no hang; a restart completes.
"${MPIRUN[@]}" "$TM" sweep "$W/grid3.json" --jobs 1 --out "$W/rank" -q > "$W/rank.out" 2>&1 &
pid=$!
for _ in $(seq 1 2400); do [ "$(count "$W/rank")" -ge 2 ] && break; sleep 0.05; done
victim=""
for p in $(ranks_of "$pid"); do
  tr '\0' '\n' < /proc/$p/environ 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && victim=$p
done
[ -n "$victim" ] || fail "could not find rank 1's process"
kill -KILL "$victim"
for _ in $(seq 1 1200); do kill -0 "$pid" 2>/dev/null || break; sleep 0.05; done
kill -0 "$pid" 2>/dev/null && { kill -KILL $(ranks_of "$pid") "$pid"; fail "the job hung after rank 1 died"; }
wait "$pid"
rc=$?
[ "$rc" -ne 0 ] || fail "the job exited 0 although rank 1 died"
[ -e "$W/rank/results.csv" ] && fail "results.csv written although rank 1 died"
done_before=$(count "$W/rank")
timeout 300 "${MPIRUN[@]}" "$TM" sweep "$W/grid3.json" --jobs 1 --out "$W/rank" > "$W/rank2.out" 2>&1 || { cat "$W/rank2.out"; fail "restart after a rank died"; }
grep -q "$((n - done_before)) computed, $done_before from earlier runs" "$W/rank2.out" || { cat "$W/rank2.out"; fail "the restart did not skip exactly the $done_before done trials"; }
same "$W/ref3" "$W/rank" "restart after a dead rank differs from the one-machine sweep"
echo "ok: rank 1 killed mid-sweep: job ended (exit $rc) after $done_before of $n trials; restart completed, byte-identical"
