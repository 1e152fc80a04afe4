#!/usr/bin/env bash
# Calibration under MPI (docs/cluster.md): a small fit (tests/mpi/
# mpi_calibrate_check.cpp) run in one process and under `mpirun -n 3
# --oversubscribe`, where each objective evaluation's trials are spread over
# the ranks, prints the same evaluations, fitted value, standard error and
# predictions, every number exactly (%a).
# Skipped (exit 77) when the build has no MPI or there is no mpirun.
# Usage: mpi_calibrate.sh TRACTION_EXE SOURCE_DIR BINARY_DIR
set -u
C="$3/mpi/traction_mpi_calibrate_check"
[ -x "$C" ] || { echo "skip: no $C in this build (-DTRACTION_WITH_MPI=ON)"; exit 77; }
command -v mpirun > /dev/null || { echo "skip: no mpirun"; exit 77; }
MPIRUN=(mpirun --oversubscribe -n 3)
[ "$(id -u)" -eq 0 ] && MPIRUN+=(--allow-run-as-root)
W=$(mktemp -d "${3:-/tmp}/mpi_calibrate.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
engine=""
# The engine: ODE if this build has it, else Bullet.
for e in ode bullet; do
  "$C" "$e" 1 > "$W/one.out" 2> "$W/one.err" && { engine=$e; break; }
done
[ -n "$engine" ] || { cat "$W/one.err"; fail "the one-process calibration failed"; }
timeout 600 "${MPIRUN[@]}" "$C" "$engine" 1 > "$W/mpi.out" 2> "$W/mpi.err" || { cat "$W/mpi.err"; fail "mpirun calibration"; }
grep -q "hand-outs" "$W/mpi.err" || { cat "$W/mpi.err"; fail "the mpirun run did not use the MPI runner"; }
diff "$W/one.out" "$W/mpi.out" > "$W/diff" || { head -20 "$W/diff"; fail "mpirun -n 3 differs from one process"; }
grep -q "^value " "$W/mpi.out" || fail "no result printed"
echo "ok: calibration ($engine, $(grep -c '^evaluation' "$W/mpi.out") evaluations) identical in one process and under mpirun -n 3; $(grep hand-outs "$W/mpi.err")"
