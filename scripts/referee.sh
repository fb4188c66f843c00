#!/usr/bin/env bash
# Runs ../shared/referee/judge.py on every model of a folder (default ../shared/data) in both styles at
# defaults and prints one table row per model and style: tone, match and target (when hatch writes
# --tone-out), bright, outside, coherence.
#   scripts/referee.sh [FOLDER] [-- extra hatch options]
# Work files go to ${OUT:-/tmp/hatch-referee}. Needs the referee's python deps (scripts/install-deps.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="$root/../shared/data"
if [ $# -gt 0 ] && [ "$1" != -- ]; then data="$1"; shift; fi
[ "${1:-}" = -- ] && shift
hatch="${BUILD_DIR:-$root/build}/hatch"
judge="$root/../shared/referee/judge.py"
out="${OUT:-/tmp/hatch-referee}"
mkdir -p "$out"
[ -x "$hatch" ] || "$root/scripts/build.sh" hatch
tone_out=0
"$hatch" --help 2>&1 | grep -q -- --tone-out && tone_out=1

printf '| model | style | tone | match | target | bright | outside | coherence |\n|---|---|---|---|---|---|---|---|\n'
for m in "$data"/*.obj "$data"/*.off "$data"/*.ply "$data"/*.stl; do
  [ -f "$m" ] || continue
  n="$(basename "${m%.*}")"
  ref="$m"
  case "$m" in
    *.ply|*.stl) ref="$out/$n.obj"; [ -f "$ref" ] || assimp export "$m" "$ref" >/dev/null ;;
  esac
  for style in lines paper; do
    base="$out/$n-$style"
    extra=()
    [ "$tone_out" = 1 ] && extra=(--tone-out "$base-tone.png")
    "$hatch" "$m" -o "$base.svg" --style "$style" --camera-out "$base.json" "${extra[@]}" "$@" 2>/dev/null
    targ=()
    [ "$tone_out" = 1 ] && targ=(--target "$base-tone.png")
    /usr/bin/python3 "$judge" "$ref" "$base.json" "$base.svg" "${targ[@]}" --json |
      /usr/bin/python3 -c '
import json, sys
r = json.loads(sys.stdin.readline())
f = lambda k: "-" if r.get(k) is None else "%.3f" % r[k]
print("| %s | %s | %s |" % (sys.argv[1], sys.argv[2],
      " | ".join(f(k) for k in ("tone", "match", "target", "bright", "outside", "coherence"))))' "$n" "$style"
  done
done
