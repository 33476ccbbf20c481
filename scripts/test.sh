#!/usr/bin/env bash
# Set-up (packages, Release build), then the whole test suite through CTest, then the CI suite of scenes and
# thresholds (scenes/ci/suite.json) through `rastertruth check`, its JUnit file in build/ci/junit.xml.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$BUILD"
ctest --output-on-failure -j2 --timeout 600
"$BUILD/app/rastertruth" check "$ROOT/scenes/ci/suite.json" --junit "$BUILD/ci/junit.xml" -o "$BUILD/ci"
