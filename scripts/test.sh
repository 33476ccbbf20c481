#!/usr/bin/env bash
# Set-up (packages, Release build), then the whole test suite through CTest.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$BUILD"
ctest --output-on-failure -j2 --timeout 600
