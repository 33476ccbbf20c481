#!/usr/bin/env bash
# Builds the libFuzzer targets with clang++ (ASan + UBSan) in build-fuzz/ and runs each for MINUTES minutes
# (default 5), seeded from scenes/, tests/ and ../shared/data (read in place, never copied into the repo).
# Corpora grow in build-fuzz/corpus/<target>; crashes land in build-fuzz/crashes/<target>/ and make the
# script exit 1. Usage: scripts/fuzz.sh [MINUTES] [TARGET...]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${RASTERTRUTH_FUZZ_BUILD:-$ROOT/build-fuzz}"
DATA="$ROOT/../shared/data"
MINUTES="${1:-5}"; shift || true
TARGETS=("${@:-fuzz_scene fuzz_gltf fuzz_suite fuzz_compare}")
read -r -a TARGETS <<< "${TARGETS[*]}"

cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DRASTERTRUTH_FUZZ=ON >/dev/null
cmake --build "$BUILD" -j2 --target "${TARGETS[@]}"

# Seed folders per target (files found by extension; missing folders are skipped).
seeds() {
  local exts
  case "$1" in
    fuzz_scene) exts='-name *.json' ;;
    fuzz_gltf) exts='-name *.gltf -o -name *.glb' ;;
    fuzz_suite) exts='-name suite*.json' ;;
    fuzz_compare) exts='-name *.png -size -64k -o -name *.exr -size -64k' ;;
  esac
  local d
  for d in "$ROOT/scenes" "$ROOT/tests" "$DATA"; do
    [ -d "$d" ] && find "$d" \( $exts \) -type f 2>/dev/null | head -200
  done
}

status=0
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t"; crashes="$BUILD/crashes/$t"; seed="$BUILD/seed/$t"
  mkdir -p "$corpus" "$crashes" "$seed"
  seeds "$t" | while read -r f; do ln -sf "$f" "$seed/$(echo "$f" | md5sum | cut -c1-16)"; done
  echo "== $t: $MINUTES min"
  if ! "$BUILD/fuzz/$t" "$corpus" "$seed" -max_total_time=$((MINUTES * 60)) -max_len=65536 -rss_limit_mb=2048 \
      -timeout=20 -artifact_prefix="$crashes/" -print_final_stats=1 2>&1 | tee "$BUILD/$t.log" | grep -E "^#[0-9]+.*DONE|stat::number_of_executed_units|ERROR|SUMMARY"; then :; fi
  if ls "$crashes" | grep -q .; then echo "$t: crash inputs in $crashes"; status=1; fi
done
exit $status
