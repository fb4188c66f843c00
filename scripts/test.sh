#!/usr/bin/env bash
# On a fresh machine: installs what is missing, builds everything, runs every test.
# Usage: scripts/test.sh              the Release build in build/ (BUILD_DIR overrides)
#        scripts/test.sh --sanitize   the whole suite built with ASan + UBSan in build-sanitize/
# With CI=true (.ci/run) both run: the Release suite, then, sanitized, the mesh, output and
# SVG-reader tests (the readers and writers of untrusted bytes): the whole sanitized suite was not
# shown to fit CI's 90 minutes on 2 cores. CI_SANITIZE_TESTS (a ctest -R regex; empty: all) overrides.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc 2>/dev/null || echo 2)"

sanitized() {
  local build="$root/build-sanitize" regex="${1:-}"
  BUILD_DIR="$build" HATCH_CMAKE_ARGS="-DHATCH_SANITIZE=ON -DHATCH_BUILD_BENCHMARKS=OFF" "$root/scripts/build.sh"
  local start=$SECONDS
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1" UBSAN_OPTIONS="print_stacktrace=1" \
    ctest --test-dir "$build" --output-on-failure -j "$jobs" ${regex:+-R "$regex"}
  echo "test.sh: sanitized suite ${regex:+($regex) }passed in $((SECONDS - start)) s"
}

if [ "${1:-}" = "--sanitize" ]; then
  sanitized
  exit 0
fi
"$root/scripts/build.sh"
ctest --test-dir "${BUILD_DIR:-$root/build}" --output-on-failure -j "$jobs"
ci_tests='^(LoadMesh|LoadErrors|LoadModels|Weld|Bounds|Fuzz|Svg|Rasterize|Png|Pdf|Output|Atomic|Suite|PlotSvg|Compare|Limits)\.'
if [ "${CI:-}" = "true" ]; then sanitized "${CI_SANITIZE_TESTS-$ci_tests}"; fi
