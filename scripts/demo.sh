#!/usr/bin/env bash
# Set-up (packages, Release build), then `rastertruth run` on the default scene; prints where the report is.
# Extra arguments go to `rastertruth run`, e.g. scripts/demo.sh --set reflection.mode=box_projected
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$ROOT"
"$BUILD/app/rastertruth" run "$@"
