#!/usr/bin/env bash
# Builds the libFuzzer targets (clang++-14, ASan + UBSan) in build-fuzz/ and runs each for
# SECONDS (default 60), one after the other, at the lowest priority. Targets: obj, off, ply
# (ASCII and binary seeds), stl (ASCII and binary seeds), svg (hatch compare's reader),
# options (the command line), config (--config TOML), plotter (TOML profiles). Seeds: the shipped models (data/),
# binary PLY and ASCII/binary STL made from them, the SVGs of tests/compare/data and
# tests/golden, data/plotters, data/presets, and the regression corpus tests/fuzz_corpus/TARGET/.
# Findings (crash-*, leak-*, timeout-*, oom-*) land in build-fuzz/findings/TARGET/: fix
# them, then copy each into tests/fuzz_corpus/TARGET/, which the normal suite replays
# (FuzzCorpus.*). Not run by CI; needs clang-14, libclang-rt-14-dev and libomp-14-dev.
# FUZZ_TIMEOUT (default 20) is libFuzzer's -timeout, in wall-clock seconds: at nice 19 on a
# busy machine a run gets a few % of a core, so raise it there and replay each timeout-*
# in a Release build to measure its CPU time before calling it a hang.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(obj off ply stl svg options config plotter)

missing=()
for p in clang-14 libclang-rt-14-dev libomp-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fuzz.sh: missing packages: ${missing[*]} (sudo apt-get install ${missing[*]})" >&2
  exit 1
fi
"$root/scripts/install-deps.sh"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DHATCH_FUZZ=ON \
  -DHATCH_BUILD_TESTS=OFF -DHATCH_BUILD_BENCHMARKS=OFF >/dev/null
for t in "${targets[@]}"; do nice cmake --build "$build" -j 2 --target "fuzz_$t" >/dev/null; done

# Seeds, per target.
seeds="$build/seeds"
rm -rf "$seeds" && mkdir -p "$seeds"/{obj,off,ply,stl,svg,options,config,plotter}
cp "$root"/data/*.obj "$seeds/obj/"
cp "$root"/data/*.off "$seeds/off/"
cp "$root"/data/*.ply "$seeds/ply/"
cp "$root"/data/plotters/*.toml "$seeds/plotter/"
cp "$root"/data/presets/*.toml "$seeds/config/"
/usr/bin/python3 "$root/scripts/fuzz_seeds.py" "$root/data" "$seeds"
cp "$root"/tests/compare/data/*.svg "$root"/tests/golden/*.svg "$seeds/svg/"
printf -- '--view\n30,20\n--size\n210,297mm\n' > "$seeds/options/view-size"
printf -- '--particles\n2000\n--style\npaper\n--light\n1,0,0\n--tone\nlevels\n' > "$seeds/options/paper-light"
printf -- '--eye\n1,2,3\n--target\n0,0,0\n--ortho\n--layers\nhatch,cross\n--creases\n40\n' > "$seeds/options/eye"
printf -- '--plotter\naxidraw-a3\n--paper\na4,landscape\n--split-ink\n50m\n--views\n0,10;90,20\n' \
  > "$seeds/options/plotter"
printf -- '--turntable\n8\n--format\nsvg,png\n--shard\n1/2\n-j\n2\n' > "$seeds/options/batch"

for t in "${targets[@]}"; do
  corpus="$build/corpus/$t" findings="$build/findings/$t"
  mkdir -p "$corpus" "$findings"
  extra=()
  [ -d "$root/tests/fuzz_corpus/$t" ] && extra=("$root/tests/fuzz_corpus/$t")
  nice -n 19 "$build/fuzz/fuzz_$t" "$corpus" "$seeds/$t" "${extra[@]}" -max_total_time="$seconds" -max_len=65536 \
    -timeout="${FUZZ_TIMEOUT:-20}" -rss_limit_mb=2048 -artifact_prefix="$findings/" -print_final_stats=1 \
    >"$build/fuzz_$t.log" 2>&1 || true
  echo "fuzz.sh: $t: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/fuzz_$t.log" | grep -o '[0-9]*$')" \
       "runs, $(find "$findings" -type f | wc -l) finding(s) in $findings (log: $build/fuzz_$t.log)"
done
