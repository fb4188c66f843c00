#!/usr/bin/env bash
# Regenerates the reference drawings tests/golden/NAME.svg from tests/golden/cases.txt
# with the hatch binary in build/ (BUILD_DIR overrides). Run it only when the drawing
# changed on purpose, and look at the result (git diff --stat; rsvg-convert the SVGs)
# before committing it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
hatch="${BUILD_DIR:-$root/build}/hatch"
[ -x "$hatch" ] || { echo "update-golden: $hatch not found: build first (scripts/build.sh hatch)" >&2; exit 1; }
golden="$root/tests/golden"
common=""
n=0
while read -r name model options; do
  case "$name" in ''|'#'*) continue ;; common) common="$model $options"; continue ;; esac
  # shellcheck disable=SC2086  # options are words
  "$hatch" "$root/data/$model" -o "$golden/$name.svg" $options $common
  n=$((n + 1))
done < "$golden/cases.txt"
echo "update-golden: wrote $n reference drawings to tests/golden/"
