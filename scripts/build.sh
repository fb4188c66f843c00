#!/usr/bin/env bash
# Configures and builds hatch (Release) in build/, installing missing packages first.
# Usage: scripts/build.sh [target...]   (default: everything); BUILD_DIR overrides build/
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
build="${BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
jobs="$(nproc 2>/dev/null || echo 2)"
if [ $# -eq 0 ]; then
  cmake --build "$build" -j "$jobs"
else
  for t in "$@"; do cmake --build "$build" -j "$jobs" --target "$t"; done
fi
