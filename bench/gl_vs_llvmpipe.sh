#!/usr/bin/env bash
# The gl renderer's passes against llvmpipe's own benchmark (../shared/perf/gl_bench.c) on the same scene
# (../shared/perf/glscene.json), interleaved in one run so that the ratios hold on a noisy machine.
#   usage: bench/gl_vs_llvmpipe.sh BUILD_DIR [REPS]   (env THREADS=2, GL_BENCH=built gl_bench, PERF=../shared/perf)
# Each rep runs gl_bench -frames 10, then rastertruth_bench --gl twice: with the scene as it is (its shadow
# filter is bilinear with pcf_radius 1: 3x3 taps of the hardware's 2x2 comparison, with a slope-scaled and a
# normal-offset tolerance: more work than gl_bench does) and like for like, the scene set to gl_bench's
# technique (LIKE: one such tap, no normal offset, no slope-scaled term, a constant bias: gl_bench's 0.0015 of
# its 39-unit window depth range, in scene units). Prints the median of the reps per pass and the ratio
# rastertruth gl / gl_bench (below 1 = ours faster), with the load average. CPU time, which does not grow
# with the machine's load as the wall clock does: ours per pass (gl.cpu_us.<pass>, the process with llvmpipe's
# threads), gl_bench's per frame (shadow + main) from /usr/bin/time of -frames 30 minus -frames 10, over 20.
set -u
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
BUILD=${1:?usage: gl_vs_llvmpipe.sh BUILD_DIR [REPS]}; REPS=${2:-5}; T=${THREADS:-2}
PERF=${PERF:-$HERE/../../shared/perf}  # the anchors, beside the project (env PERF elsewhere)
BENCH=$BUILD/bench/rastertruth_bench
[ -x "$BENCH" ] || { echo "no $BENCH: build the project (Release) first"; exit 2; }
[ -f "$PERF/glscene.json" ] || { echo "no $PERF/glscene.json"; exit 2; }
GLB=${GL_BENCH:-}
if [ -z "$GLB" ]; then
  GLB=$(mktemp -d)/gl_bench
  gcc -O2 -o "$GLB" "$PERF/gl_bench.c" -lEGL -lOpenGL -lm || { echo "gl_bench does not build (libegl-dev libgl-dev libopengl-dev)"; exit 2; }
fi
med() { sort -g | awk '{a[NR]=$1} END{if(NR==0){print "nan"} else if(NR%2){print a[(NR+1)/2]} else {print (a[NR/2]+a[NR/2+1])/2}}'; }
num() { grep -o "$1=[0-9.]*" | head -n 1 | cut -d= -f2; }
pass() { grep 'render_gl  ' | grep -o " $1 [0-9.]*" | awk '{print $2}'; }
cpu() { grep 'process CPU' | grep -o " $1 [0-9.]*" | awk '{print $2}'; }
# user + system seconds of one gl_bench run with $1 frames
bench_cpu() { LP_NUM_THREADS=$T /usr/bin/time -f "%U %S" "$GLB" -frames "$1" 2>&1 >/dev/null | tail -n 1 | awk '{print $1 + $2}'; }
LIKE=(--set lights.0.shadow.pcf_radius=0 --set lights.0.shadow.normal_offset=0 --set lights.0.shadow.slope_bias=0
      --set lights.0.shadow.bias=0.0585)
declare -A S
add() { S[$1]+="$2"$'\n'; }
load0=$(cut -d' ' -f1-3 /proc/loadavg)
for r in $(seq 1 "$REPS"); do
  o=$(LP_NUM_THREADS=$T "$GLB" -frames 10 2>/dev/null)
  add llvmpipe.shadow "$(echo "$o" | num shadow_ms)"; add llvmpipe.main "$(echo "$o" | num main_ms)"
  b=$(LP_NUM_THREADS=$T "$BENCH" --gl --scene "$PERF/glscene.json" --size 1024 --runs 5)
  add gl.shadow "$(echo "$b" | pass shadow)"; add gl.main "$(echo "$b" | pass main)"
  add gl.cpu "$(echo "$b" | cpu shadow) $(echo "$b" | cpu main)"
  b=$(LP_NUM_THREADS=$T "$BENCH" --gl --scene "$PERF/glscene.json" --size 1024 --runs 5 "${LIKE[@]}")
  add gl1.shadow "$(echo "$b" | pass shadow)"; add gl1.main "$(echo "$b" | pass main)"
  add gl1.cpu "$(echo "$b" | cpu shadow) $(echo "$b" | cpu main)"
  if [ -x /usr/bin/time ]; then
    c10=$(bench_cpu 10); c30=$(bench_cpu 30)
    add llvmpipe.cpu "$(awk -v a="$c10" -v b="$c30" 'BEGIN{printf "%.2f", (b - a) / 20 * 1000}')"
  fi
done
m() { printf '%s' "${S[$1]:-}" | grep -v '^$' | med; }
msum() { printf '%s' "${S[$1]:-}" | grep -v '^$' | awk '{print $1 + $2}' | med; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN{ if (b+0 > 0 && a+0 > 0) printf "%.2f", a/b; else print "nan" }'; }
echo "machine: $(nproc) cpus, LP_NUM_THREADS $T, reps $REPS, load before $load0, after $(cut -d' ' -f1-3 /proc/loadavg)"
for p in shadow main; do
  echo "gl $p pass (scene, more work: 3x3 taps) rastertruth $(m gl.$p) ms   gl_bench $(m llvmpipe.$p) ms   ratio $(ratio "$(m gl.$p)" "$(m llvmpipe.$p)")"
  echo "gl $p pass (like for like: gl_bench's)  rastertruth $(m gl1.$p) ms   gl_bench $(m llvmpipe.$p) ms   ratio $(ratio "$(m gl1.$p)" "$(m llvmpipe.$p)")"
done
if [ -n "${S[llvmpipe.cpu]:-}" ]; then
  echo "CPU ms, shadow + main (scene)             rastertruth $(msum gl.cpu)   gl_bench $(m llvmpipe.cpu) per frame   ratio $(ratio "$(msum gl.cpu)" "$(m llvmpipe.cpu)")"
  echo "CPU ms, shadow + main (like for like)    rastertruth $(msum gl1.cpu)   gl_bench $(m llvmpipe.cpu) per frame   ratio $(ratio "$(msum gl1.cpu)" "$(m llvmpipe.cpu)")"
fi
