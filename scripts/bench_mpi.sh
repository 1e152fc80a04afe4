#!/usr/bin/env bash
# Trials per second of `traction-mpi sweep` with 1, 2 and 4 ranks (one thread
# each) on this machine, and the scheduling overhead measured directly: the
# time rank 0 spends per hand-out and the time the other ranks wait for an
# answer, against the mean trial time (docs/cluster.md, docs/performance.md).
#   scripts/bench_mpi.sh [BUILD_DIR] [RANKS...]
set -euo pipefail
B=${1:-build}
shift || true
RANKS=("$@")
[ ${#RANKS[@]} -gt 0 ] || RANKS=(1 2 4)
TM="$B/traction-mpi"
[ -x "$TM" ] || { echo "no $TM: configure with -DTRACTION_WITH_MPI=ON" >&2; exit 1; }
MPIRUN=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && MPIRUN+=(--allow-run-as-root)
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
# 2 devices x 12 angles of a 3 s protocol on Bullet: 24 trials.
cat > "$W/grid.json" <<J
{"devices": ["inclined", "sitting"], "angles_deg": [5, 8, 10, 12, 15, 18, 20, 22, 25, 28, 30, 35],
 "engines": ["bullet"],
 "protocols": [{"base": "ch45", "name": "bench", "settle_s": 1.0, "settle_max_s": 1.0, "baseline_window_s": 0.2,
                "measure_window_s": 0.2, "ramp_s": 1.0, "hold_s": 1.0}]}
J
n=24
echo "$(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
printf "%6s %10s %12s %14s %22s %22s\n" ranks wall_s trials/s mean_trial_s "rank0 per hand-out" "worker wait/answer"
for r in "${RANKS[@]}"; do
  rm -rf "$W/out"
  t0=$(date +%s.%N)
  TRACTION_MPI_STATS=1 "${MPIRUN[@]}" -n "$r" "$TM" sweep "$W/grid.json" --jobs 1 --out "$W/out" -q \
    > "$W/log" 2> "$W/err"
  t1=$(date +%s.%N)
  wall=$(echo "$t1 - $t0" | bc -l)
  mean=$(awk -F, 'NR > 1 { s += $3; k++ } END { printf "%.4f", s / k }' "$W/out/timing.csv")
  h=$(grep -o 'rank 0: [0-9]* hand-outs, [0-9.]* us' "$W/err" | awk '{print $5}' || true)
  w=$(grep -o 'waited [0-9.]* us' "$W/err" | awk '{s += $2; k++} END {if (k) printf "%.1f", s / k}' || true)
  printf "%6d %10.2f %12.2f %14s %19s us %19s us\n" "$r" "$wall" "$(echo "$n / $wall" | bc -l)" "$mean" \
    "${h:--}" "${w:--}"
done
