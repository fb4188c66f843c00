#!/usr/bin/env bash
# Configures and builds hatch (Release) in build/, installing missing packages first.
# Usage: scripts/build.sh [target...]   (default: everything); BUILD_DIR overrides build/
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
build="${BUILD_DIR:-$root/build}"
launcher=()
# ccache, where the machine has it, makes rebuilds of unchanged sources free (optional).
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# HATCH_CMAKE_ARGS: extra configure arguments, e.g. -DHATCH_SANITIZE=ON (scripts/test.sh --sanitize).
# shellcheck disable=SC2086  # several words
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" ${HATCH_CMAKE_ARGS:-} >/dev/null
jobs="$(nproc 2>/dev/null || echo 2)"
if [ $# -eq 0 ]; then
  cmake --build "$build" -j "$jobs"
else
  for t in "$@"; do cmake --build "$build" -j "$jobs" --target "$t"; done
fi
