#!/usr/bin/env bash
# Set-up (packages, Release build), then the whole test suite through CTest, then the CI suite of scenes and
# thresholds (scenes/ci/suite.json) through `rastertruth check` against its golden baseline (scenes/ci/baseline,
# docs/ci.md), its JUnit file in build/ci/junit.xml.
# --sanitize [TEST...]: instead, the CTest suite built with ASan + UBSan in build-asan/ (RASTERTRUTH_SANITIZE);
# any sanitizer report fails its test. Naming test binaries (test_core test_compare ...) builds and runs only
# those, as .ci/run does; without names, all of them.
set -euo pipefail
if [ "${1:-}" = "--sanitize" ]; then
  ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  BUILD="${RASTERTRUTH_ASAN_BUILD:-$ROOT/build-asan}"
  LAUNCHER=(); command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # -O1, as the sanitizers' documentation advises: fast enough to run, much faster to compile than -O2
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -DNDEBUG" \
    -DRASTERTRUTH_SANITIZE=address,undefined "${LAUNCHER[@]}" >/dev/null
  shift
  TESTS=("$@"); [ ${#TESTS[@]} -eq 0 ] && TESTS=(test_core test_raster test_raytrace test_compare test_app test_sweep test_gl)
  # the tests and the command they run; not the benchmarks
  cmake --build "$BUILD" -j2 --target rastertruth "${TESTS[@]}"
  cd "$BUILD"
  # Embree and TBB keep thread-local pools until exit: leaks at exit are theirs, not ours.
  export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:${ASAN_OPTIONS:-}"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
  PATTERN="^($(IFS='|'; echo "${TESTS[*]}")):"  # CTest names each case "test_core:<Catch2 name>"
  ctest --output-on-failure -j2 --timeout 1800 -R "$PATTERN"
  exit 0
fi
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$BUILD"
ctest --output-on-failure -j2 --timeout 600
"$BUILD/app/rastertruth" check "$ROOT/scenes/ci/suite.json" --junit "$BUILD/ci/junit.xml" -o "$BUILD/ci" \
  --baseline "$ROOT/scenes/ci/baseline" --fail baseline.raster.rmse=1e-5 --fail baseline.truth.rmse=1e-5
