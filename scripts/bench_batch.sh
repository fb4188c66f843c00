#!/usr/bin/env bash
# Batch speed (scripts/bench.sh batch): ../shared/data's models at defaults as one
# batch (-j 2) and as a shell loop of single hatch runs; --turntable 8 on one model
# against 8 single runs of its views. Wall times, models (or views) per minute.
#   scripts/bench.sh batch [build-dir]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
data="$root/../shared/data"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target hatch -j2 >/dev/null
hatch="$build/hatch"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/loop" "$tmp/views"  # single runs write into existing folders only
mapfile -t models < <(find "$data" -maxdepth 1 -type f \( -iname '*.obj' -o -iname '*.ply' -o -iname '*.stl' \
  -o -iname '*.off' \) | LC_ALL=C sort)
now() { date +%s.%N; }
# rate N START END: wall seconds and N per minute
rate() {
  python3 -c "import sys; n, t = int(sys.argv[1]), float(sys.argv[3]) - float(sys.argv[2])
print(f'{t:8.1f} s {60 * n / t:8.1f}/min')" "$@"
}

t0=$(now)
for m in "${models[@]}"; do "$hatch" "$m" -o "$tmp/loop/$(basename "${m%.*}").svg" -q 2>/dev/null || true; done
t1=$(now)
"$hatch" "$data" -o "$tmp/batch/" -j 2 -q 2>/dev/null || true
t2=$(now)
spot="$data/spot.obj"
for k in 0 1 2 3 4 5 6 7; do "$hatch" "$spot" -o "$tmp/views/spot-$k.svg" --view "$((30 + 45 * k)),20" -q; done
t3=$(now)
"$hatch" "$spot" -o "$tmp/tt/" --turntable 8 -q
t4=$(now)

n=${#models[@]}
echo "# $(hostname): $(nproc) CPUs, load $(cut -d' ' -f1-3 /proc/loadavg); ${n} models of ../shared/data at defaults"
printf '%-44s %10s %12s\n' run wall rate
printf '%-44s %s\n' "loop of $n single runs" "$(rate "$n" "$t0" "$t1")"
printf '%-44s %s\n' "one batch, -j 2" "$(rate "$n" "$t1" "$t2")"
printf '%-44s %s\n' "spot: 8 single runs (one view each)" "$(rate 8 "$t2" "$t3")"
printf '%-44s %s\n' "spot: --turntable 8 (one load and seeding)" "$(rate 8 "$t3" "$t4")"
