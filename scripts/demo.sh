#!/usr/bin/env bash
# Set-up (packages, Release build), then `rastertruth run` on the default scene; prints where the report is.
# Extra arguments go to `rastertruth run`, e.g. scripts/demo.sh --set reflection.mode=box_projected;
# scripts/demo.sh figures [-o DIR] runs `rastertruth figures` instead (chapter 15's figures as a gallery).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$ROOT"
if [ "${1:-}" = figures ]; then
    shift
    exec "$BUILD/app/rastertruth" figures "$@"
fi
"$BUILD/app/rastertruth" run "$@"
