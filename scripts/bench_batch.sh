#!/usr/bin/env bash
# Batch speed (scripts/bench.sh batch): ../shared/data's models at defaults as one
# batch (-j 2) and as a shell loop of single hatch runs; --turntable 8 on one model
# against 8 single runs of its views (at the default threads, and at --threads 1).
# Each run REPS times (default 3), the runs of one repetition back to back; prints
# the median wall time and models (or views) per minute, and the load average.
#   [REPS=3] scripts/bench.sh batch [build-dir]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
reps="${REPS:-3}"
data="$root/../shared/data"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target hatch -j2 >/dev/null
hatch="$build/hatch"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mapfile -t models < <(find "$data" -maxdepth 1 -type f \( -iname '*.obj' -o -iname '*.ply' -o -iname '*.stl' \
  -o -iname '*.off' \) | LC_ALL=C sort)
spot="$data/spot.obj"
now() { date +%s.%N; }

# The five runs; each prints its wall seconds. Outputs go to a fresh folder.
loop() {
  mkdir -p "$tmp/loop"  # a single run writes into an existing folder only
  for m in "${models[@]}"; do "$hatch" "$m" -o "$tmp/loop/$(basename "${m%.*}").svg" -q 2>/dev/null || true; done
}
batch() { "$hatch" "$data" -o "$tmp/batch/" -j 2 -q 2>/dev/null || true; }
views() {  # views THREADS: the turntable's 8 views as single runs
  mkdir -p "$tmp/views"
  for k in 0 1 2 3 4 5 6 7; do
    "$hatch" "$spot" -o "$tmp/views/spot-$k.svg" --view "$((30 + 45 * k)),20" --threads "$1" -q
  done
}
turntable() { "$hatch" "$spot" -o "$tmp/tt/" --turntable 8 -q 2>/dev/null; }
runs=(loop batch "views 0" "views 1" turntable)
declare -A times
loads=""
for ((r = 0; r < reps; ++r)); do
  for run in "${runs[@]}"; do
    rm -rf "$tmp/loop" "$tmp/batch" "$tmp/views" "$tmp/tt"
    t0=$(now)
    $run
    t1=$(now)
    times[$run]+="$(python3 -c "print(f'{$t1 - $t0:.2f}')") "
  done
  loads+="$(cut -d' ' -f1 /proc/loadavg) "
done

n=${#models[@]}
echo "# $(hostname): $(nproc) CPUs, load average (1 min) after each repetition: $loads"
echo "# ${n} models of ../shared/data at defaults; medians of $reps, the runs of a repetition back to back"
python3 - "$n" "${times[loop]}" "${times[batch]}" "${times[views 0]}" "${times[views 1]}" "${times[turntable]}" <<'PY'
import statistics, sys
n = int(sys.argv[1])
rows = [("loop of %d single runs" % n, n), ("one batch, -j 2", n),
        ("spot: 8 single runs (one view each)", 8), ("spot: 8 single runs, --threads 1", 8),
        ("spot: --turntable 8", 8)]
print(f"{'run':44s} {'median wall':>12s} {'rate':>10s}   all")
for (name, count), text in zip(rows, sys.argv[2:]):
    t = [float(x) for x in text.split()]
    m = statistics.median(t)
    print(f"{name:44s} {m:10.1f} s {60 * count / m:7.1f}/min   {' '.join(f'{x:.1f}' for x in t)}")
PY
