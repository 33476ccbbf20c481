#!/usr/bin/env bash
# Builds the libFuzzer targets with clang++ (ASan + UBSan) in build-fuzz/ and runs each for MINUTES minutes
# (default 5), seeded from scenes/, tests/ and ../shared/data (read in place, never copied into the repo).
# Corpora grow in build-fuzz/corpus/<target>; crashes land in build-fuzz/crashes/<target>/ and make the
# script exit 1. Usage: scripts/fuzz.sh [--no-build] [MINUTES] [TARGET...]; RASTERTRUTH_DATA names another shared
# data folder. Each run appends "target seconds executions date" to build-fuzz/runs.txt (the README's totals).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${RASTERTRUTH_FUZZ_BUILD:-$ROOT/build-fuzz}"
DATA="${RASTERTRUTH_DATA:-$ROOT/../shared/data}"
BUILD_FIRST=1
if [ "${1:-}" = "--no-build" ]; then BUILD_FIRST=0; shift; fi
MINUTES="${1:-5}"; shift || true
TARGETS=("${@:-fuzz_scene fuzz_gltf fuzz_suite fuzz_compare}")
read -r -a TARGETS <<< "${TARGETS[*]}"

if [ "$BUILD_FIRST" = 1 ]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DRASTERTRUTH_FUZZ=ON >/dev/null
  cmake --build "$BUILD" -j2 --target "${TARGETS[@]}"
fi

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

# A .gltf whose buffers and images are files next to it, made self-contained (data: URIs) as a .gltf and as a
# .glb holding only its JSON chunk (the fuzzer's bytes live in /dev/shm, where relative URIs resolve to nothing);
# skipped when over the fuzzer's 64 KiB input limit.
embed_gltf() {
  python3 - "$1" "$2" <<'PY'
import base64, json, os, struct, sys
src, out = sys.argv[1], sys.argv[2]
doc = json.load(open(src))
for kind, mime in (("buffers", "application/octet-stream"), ("images", "image/png")):
    for item in doc.get(kind, []):
        uri = item.get("uri", "")
        if uri and not uri.startswith("data:"):
            data = open(os.path.join(os.path.dirname(src), uri), "rb").read()
            item["uri"] = "data:%s;base64,%s" % (item.get("mimeType", mime), base64.b64encode(data).decode())
text = json.dumps(doc, separators=(",", ":")).encode()
text += b" " * (-len(text) % 4)
if len(text) + 20 > 65536:
    sys.exit(0)  # over the fuzzer's -max_len: it would only see a truncated file
open(out + ".gltf", "wb").write(text)
open(out + ".glb", "wb").write(b"glTF" + struct.pack("<II", 2, 20 + len(text)) + struct.pack("<I", len(text)) + b"JSON" + text)
PY
}

# Leaks inside dependencies (OpenImageIO), one function each, with why: fuzz/lsan.supp.
export LSAN_OPTIONS="suppressions=$ROOT/fuzz/lsan.supp:${LSAN_OPTIONS:-}"

# fuzz_compare's seeds: pairs of 16x16 images made from the seed images (as PNG and as float EXR), in the
# target's format: the first file's length as 4 little-endian bytes, then both files. Reads paths on stdin.
compare_seeds() {
  local tmp i=0 f
  tmp=$(mktemp -d)
  while read -r f; do
    [ "$i" -lt 12 ] || break
    oiiotool "$f" --ch R,G,B --resize 16x16 -o "$tmp/$i.png" >/dev/null 2>&1 &&
      oiiotool "$tmp/$i.png" -d float -o "$tmp/$i.exr" >/dev/null 2>&1 && i=$((i + 1))
  done
  python3 - "$tmp" "$1" <<'PY'
import glob, os, struct, sys
tmp, out = sys.argv[1], sys.argv[2]
files = sorted(glob.glob(tmp + "/*"))
for k, a in enumerate(files):
    for b in {a, files[(k + 1) % len(files)], files[(k + 2) % len(files)]}:
        x, y = open(a, "rb").read(), open(b, "rb").read()
        name = "pair-%s-%s" % (os.path.basename(a), os.path.basename(b))
        open(os.path.join(out, name), "wb").write(struct.pack("<I", len(x)) + x + y)
PY
  rm -rf "$tmp"
}

status=0
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t"; crashes="$BUILD/crashes/$t"; seed="$BUILD/seed/$t"
  mkdir -p "$corpus" "$crashes" "$seed"
  if [ "$t" = fuzz_compare ]; then seeds "$t" | compare_seeds "$seed"; fi
  [ "$t" = fuzz_compare ] || seeds "$t" | while read -r f; do
    name="$seed/$(echo "$f" | md5sum | cut -c1-16)"
    if [ "$t" = fuzz_gltf ] && [ "${f##*.}" = gltf ]; then embed_gltf "$f" "$name" || true; else ln -sf "$f" "$name"; fi
  done
  echo "== $t: $MINUTES min"
  if ! "$BUILD/fuzz/$t" "$corpus" "$seed" -max_total_time=$((MINUTES * 60)) -max_len=65536 -rss_limit_mb=2048 \
      -timeout=20 -artifact_prefix="$crashes/" -print_final_stats=1 2>&1 | tee "$BUILD/$t.log" | grep -E "^#[0-9]+.*DONE|stat::number_of_executed_units|ERROR|SUMMARY"; then :; fi
  # libFuzzer's last line: "Done 123456 runs in 1800 second(s)" (absent after a crash)
  done_line=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$BUILD/$t.log" | tail -n 1 || true)
  read -r _ execs _ _ secs _ <<< "${done_line:-Done 0 runs in 0 second}"
  echo "$t $secs $execs $(date -u +%FT%TZ)" >> "$BUILD/runs.txt"
  # slow-unit-* files are reports (a unit over 10 s), not findings that stop the run
  if ls "$crashes" | grep -qv '^slow-unit-'; then echo "$t: crash inputs in $crashes"; status=1; fi
done
exit $status
