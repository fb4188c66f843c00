#!/usr/bin/env bash
# Builds hatch_bench (Release) and runs it, printing a table of medians.
#   scripts/bench.sh [build-dir] [extra benchmark args, e.g. --benchmark_filter=solve]
# Environment: REPS (default 5) repetitions per benchmark; THREADS (default: all cores).
#   scripts/bench.sh pipeline [build-dir] [scripts/bench_pipeline.py args, e.g. --rows cow --bin OLD/hatch]
# builds hatch and times the whole command over a size ladder (models subdivided into
# build-dir/ladder), one thread and two, medians of REPS (default 3).
#   scripts/bench.sh batch [build-dir]: a batch against a shell loop of single runs (bench_batch.sh)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
if [ "${1:-}" = batch ]; then
  shift
  exec "$root/scripts/bench_batch.sh" "$@"
fi
if [ "${1:-}" = pipeline ]; then
  shift
  build="${1:-$root/build-bench}"
  shift || true
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" --target hatch -j"$(nproc)" >/dev/null
  exec python3 "$root/scripts/bench_pipeline.py" --bin "$build/hatch" --ladder "$build/ladder" \
    --reps "${REPS:-3}" "$@"
fi
build="${1:-$root/build-bench}"
shift || true
reps="${REPS:-5}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DHATCH_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build" --target hatch_bench -j"$(nproc)" >/dev/null
json="$build/bench/hatch_bench.json"
OMP_NUM_THREADS="${THREADS:-$(nproc)}" "$build/bench/hatch_bench" --benchmark_repetitions="$reps" \
  --benchmark_report_aggregates_only=true --benchmark_out="$json" --benchmark_out_format=json "$@" >/dev/null
python3 - "$json" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
ctx = data["context"]
print(f"# {ctx.get('host_name', '')}: {ctx.get('num_cpus')} CPUs, load {ctx.get('load_avg')}, "
      f"medians of {data['benchmarks'][0].get('repetitions', 1)} repetitions; times per step are wall")
cols = ["ms_step", "neigh_ms", "forces_ms", "collide_ms", "rebuilds", "nbrs", "rss_MB"]
print(f"{'benchmark':46s} {'wall ms':>10s} {'cpu ms':>10s} " + " ".join(f"{c:>10s}" for c in cols))
# Medians when repeated (REPS > 1), else the single runs.
want = "median" if any(b.get("aggregate_name") == "median" for b in data["benchmarks"]) else None
for b in data["benchmarks"]:
    if b.get("aggregate_name") != want:
        continue
    name = b["run_name"].replace("/iterations:1", "").replace("/real_time", "")
    cells = " ".join(f"{b[c]:10.3f}" if c in b else f"{'':>10s}" for c in cols)
    print(f"{name:46s} {b['real_time']:10.2f} {b['cpu_time']:10.2f} {cells}")
PY
