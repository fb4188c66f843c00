#!/usr/bin/env bash
# Configures and builds hatch (Release) in build/, installing missing packages first.
# Usage: scripts/build.sh [target...]   (default: everything)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
jobs="$(nproc 2>/dev/null || echo 2)"
if [ $# -eq 0 ]; then
  cmake --build "$root/build" -j "$jobs"
else
  for t in "$@"; do cmake --build "$root/build" -j "$jobs" --target "$t"; done
fi
