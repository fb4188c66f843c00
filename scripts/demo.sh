#!/usr/bin/env bash
# On a fresh machine: installs what is missing, builds, renders a shipped model.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh" hatch
model="${1:-$root/data/spot.obj}"
name="$(basename "${model%.*}")"
mkdir -p "$root/out"
for ext in svg pdf; do
  "${BUILD_DIR:-$root/build}/hatch" "$model" -o "$root/out/$name.$ext" --view 30,20
done
echo "demo: wrote $root/out/$name.svg and $root/out/$name.pdf"
