#!/usr/bin/env bash
# The discovery benchmark (benchmarks/discovery_grid.cpp) under MPI
# (docs/cluster.md): a tiny grid (one effect's size at lambda 20, one null
# discovery run, 2 angles x 2 devices, the quick protocol) run in one process
# and under `mpirun -n 3 --oversubscribe` writes the same sizes, decisions
# and numbers (sizes.csv, runs.csv but its wall-time column, confusion.md but
# its wall-time line).
# Skipped (exit 77) without MPI, mpirun or the benchmark program.
# Usage: mpi_discovery_grid.sh TRACTION_EXE SOURCE_DIR BINARY_DIR
set -u
G="$(dirname "$1")/benchmarks/traction_discovery_grid"
[ -x "$G" ] || { echo "skip: no $G in this build"; exit 77; }
[ -x "$(dirname "$1")/traction-mpi" ] || { echo "skip: this build has no MPI (-DTRACTION_WITH_MPI=ON)"; exit 77; }
command -v mpirun > /dev/null || { echo "skip: no mpirun"; exit 77; }
MPIRUN=(mpirun --oversubscribe -n 3)
[ "$(id -u)" -eq 0 ] && MPIRUN+=(--allow-run-as-root)
W=$(mktemp -d "${3:-/tmp}/mpi_discovery.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
args=(--effects shear_freedom --lambdas 20 --angles 10,30 --reps 0 --null-reps 1 --bootstrap 20 --jobs 1)
# The same relative --out in two directories: the command line is in confusion.md.
mkdir -p "$W/1" "$W/3"
(cd "$W/1" && "$G" "${args[@]}" --out res > ../one.out 2> ../one.err) || { tail "$W/one.err"; fail "one-process run"; }
(cd "$W/3" && timeout 900 "${MPIRUN[@]}" "$G" "${args[@]}" --out res > ../mpi.out 2> ../mpi.err) || { tail "$W/mpi.err"; fail "mpirun run"; }
ln -s "$W/1/res" "$W/one"
ln -s "$W/3/res" "$W/mpi"
for f in sizes.csv; do cmp "$W/one/$f" "$W/mpi/$f" || fail "$f differs"; done
cut -d, -f1-$(( $(head -1 "$W/one/runs.csv" | tr ',' '\n' | wc -l) - 1 )) "$W/one/runs.csv" > "$W/one.runs"
cut -d, -f1-$(( $(head -1 "$W/mpi/runs.csv" | tr ',' '\n' | wc -l) - 1 )) "$W/mpi/runs.csv" > "$W/mpi.runs"
diff "$W/one.runs" "$W/mpi.runs" || fail "runs.csv differs (wall time aside)"
diff <(grep -v 'wall time' "$W/one/confusion.md") <(grep -v 'wall time' "$W/mpi/confusion.md") || fail "confusion.md differs"
[ "$(wc -l < "$W/one.runs")" -ge 2 ] || fail "no discovery run in runs.csv"
echo "ok: discovery benchmark: sizes, the null run's decision and numbers identical in one process and under mpirun -n 3"
