#!/usr/bin/env bash
# On a fresh machine: installs what is missing, builds everything, runs every test.
# Usage: scripts/test.sh              the Release build in build/ (BUILD_DIR overrides)
#        scripts/test.sh --sanitize   the whole suite built with ASan + UBSan in build-sanitize/
# With CI=true (.ci/run) both run: the Release suite, then, sanitized, the executables that test the
# readers and writers of untrusted bytes (mesh, output, compare's SVG reader, the fuzz corpus), built
# alone: the whole sanitized tree on top of the Release one took CI 62 minutes of its 90 on 2 cores.
# CI_SANITIZE_TESTS (a ctest -R regex; empty: all) builds the whole sanitized tree and runs those instead.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc 2>/dev/null || echo 2)"

# sanitized [REGEX]: the whole tree with ASan + UBSan, the tests matching REGEX (default: all).
# sanitized --only TARGET...: only those test executables, all their tests (the unbuilt ones'
# placeholders, TARGET_NOT_BUILT, are left out).
sanitized() {
  local build="$root/build-sanitize" select=()
  if [ "${1:-}" = "--only" ]; then
    shift
    select=(-E '_NOT_BUILT$')
  else
    [ -n "${1:-}" ] && select=(-R "$1")
    set --
  fi
  BUILD_DIR="$build" HATCH_CMAKE_ARGS="-DHATCH_SANITIZE=ON -DHATCH_BUILD_BENCHMARKS=OFF" "$root/scripts/build.sh" "$@"
  local start=$SECONDS
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1" UBSAN_OPTIONS="print_stacktrace=1" \
    ctest --test-dir "$build" --output-on-failure -j "$jobs" "${select[@]}"
  echo "test.sh: sanitized suite ${*:+($*) }passed in $((SECONDS - start)) s"
}

if [ "${1:-}" = "--sanitize" ]; then
  sanitized
  exit 0
fi
"$root/scripts/build.sh"
ctest --test-dir "${BUILD_DIR:-$root/build}" --output-on-failure -j "$jobs"
if [ "${CI:-}" = "true" ]; then
  if [ -n "${CI_SANITIZE_TESTS+set}" ]; then
    sanitized "$CI_SANITIZE_TESTS"
  else
    sanitized --only mesh_test output_test compare_test fuzz_corpus_test
  fi
fi
