#!/usr/bin/env bash
# The software raster's passes against llvmpipe (../shared/perf/gl_bench.c), as side_by_side.sh times them, and
# against gl_bench doing the work our scenes ask for, interleaved in one run so that the ratios hold on a noisy
# machine.
#   usage: bench/raster_vs_llvmpipe.sh BUILD_DIR [REPS]   (env THREADS=2, PERF=../shared/perf)
#
# gl_bench's main pass takes one sampler2DShadow tap (the hardware's 2x2 comparison) into an RGBA8 target from an
# RGBA8 texture; its cube pass draws the ground with one texture lookup, unlit. glscene.json asks for 3x3 such
# taps (shadow filter bilinear, pcf_radius 1), and rastertruth renders and samples RGBA32F; fig15_8's faces light
# the ground by a point light. This script builds gl_bench and three copies of it, each changed by a text
# substitution of gl_bench.c at run time (nothing of it is kept in the project):
#   scene_filter  the scene's 3x3 taps, in four GL_LINEAR taps between texel pairs (as the gl renderer's
#                 linear_pcf_2d, gl/shaders/shadow_15_5_2.glsl: the same texels and weights as the nine taps);
#   float         RGBA32F texture, main target and cube faces;
#   like_ours     both, and the cube faces lit by fig15_8's point light (diffuse, inverse square).
# Each rep runs every gl_bench (-frames 10; -cube for the cube pass) and rastertruth_bench --raster-passes
# (--runs 5) on glscene.json as it is and with gl_bench's one tap (pcf_radius 0), and on fig15_8 for its six 256²
# faces. Prints the medians of the reps and, per pair, the median of the per-rep ratios rastertruth / llvmpipe
# (below 1 = ours faster). The scenes differ in the faces (fig15_8's single ground plane and blue cube against
# gl_bench's tessellated ground), so that row compares passes of the same kind, not the same image.
set -u
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
BUILD=${1:?usage: raster_vs_llvmpipe.sh BUILD_DIR [REPS]}; REPS=${2:-5}; T=${THREADS:-2}
PERF=${PERF:-$HERE/../../shared/perf}  # the anchors, beside the project (env PERF elsewhere)
BENCH=$BUILD/bench/rastertruth_bench
SCENES=$HERE/../scenes
[ -x "$BENCH" ] || { echo "no $BENCH: build the project (Release) first"; exit 2; }
for f in glscene.json gl_bench.c; do [ -f "$PERF/$f" ] || { echo "no $PERF/$f"; exit 2; }; done
command -v python3 >/dev/null || { echo "missing python3"; exit 2; }
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT

# The copies of gl_bench.c. Exit 3 when a substitution no longer finds its text (gl_bench.c has changed).
python3 - "$PERF/gl_bench.c" "$W" <<'EOF' || { echo "gl_bench.c has changed: update the substitutions"; exit 3; }
import sys
src = open(sys.argv[1]).read()
one_tap = 'texture(uShadow, vec3(sc.xy, sc.z-0.0015))'
main_start = '"void main(){ vec3 n=normalize(vN);'
unlit = 'o=vec4(texture(uTex,vUV).rgb,1);}'
for text in (one_tap, main_start, unlit, 'GL_RGBA8'):
    if text not in src:
        sys.exit(1)
# Pair k of the three taps along one axis from texel position t: its position and weight (linear_pcf_2d, r = 1).
scene_filter = (
    '"vec2 pair_tap(float t, int k){ float b=floor(t-0.5), f=t-0.5-b; float w0=k==0?1.0-f:1.0, w1=k==1?f:1.0;'
    ' return vec2(b-1.0+float(2*k)+0.5+w1/(w0+w1), w0+w1); }\\n"\n'
    '  "float pcf3x3(vec3 sc){ vec2 t=sc.xy*2048.0; float a=0.0; for(int ky=0;ky<=1;ky++){ vec2 y=pair_tap(t.y,ky);'
    ' for(int kx=0;kx<=1;kx++){ vec2 x=pair_tap(t.x,kx);'
    ' a+=x.y*y.y*texture(uShadow, vec3(x.x/2048.0, y.x/2048.0, sc.z-0.0015)); } } return a/9.0; }\\n"\n  ')
# fig15_8's sun: a point light at (3, 6, 5), intensity 60, ambient 0.08.
lit = ('vec3 L=vec3(3.0,6.0,5.0)-vP; float d2=dot(L,L);'
       ' o=vec4(texture(uTex,vUV).rgb*(0.08+max(dot(normalize(vN),L*inversesqrt(d2)),0.0)*60.0/d2),1);}')
def copy(name, filtered, floats, lit_faces):
    s = src
    if filtered:
        s = s.replace(one_tap, 'pcf3x3(sc)').replace(main_start, scene_filter + main_start)
    if floats:
        s = s.replace('GL_RGBA8', 'GL_RGBA32F')
    if lit_faces:
        s = s.replace(unlit, lit)
    open(sys.argv[2] + '/' + name + '.c', 'w').write(s)
copy('gl_bench', False, False, False)
copy('scene_filter', True, False, False)
copy('float', False, True, False)
copy('like_ours', True, True, True)
EOF
for v in gl_bench scene_filter float like_ours; do
  gcc -O2 -o "$W/$v" "$W/$v.c" -lEGL -lOpenGL -lm 2>/dev/null ||
    { echo "gl_bench does not build (needs gcc libegl-dev libgl-dev libopengl-dev)"; exit 2; }
done

med() { sort -g | awk '{a[NR]=$1} END{if(NR==0){print "nan"} else if(NR%2){print a[(NR+1)/2]} else {print (a[NR/2]+a[NR/2+1])/2}}'; }
num() { grep -o "$1=[0-9.]*" | head -n 1 | cut -d= -f2; }
field() { tail -n 1 | grep -o "$1 [0-9.]*" | awk '{print $2}'; }
declare -A S
add() { S[$1]+="$2"$'\n'; }
load0=$(cut -d' ' -f1-3 /proc/loadavg)
for r in $(seq 1 "$REPS"); do
  for v in gl_bench scene_filter float like_ours; do
    add "$v.main" "$(LP_NUM_THREADS=$T "$W/$v" -frames 10 2>/dev/null | num main_ms)"
    add "$v.cube" "$(LP_NUM_THREADS=$T "$W/$v" -frames 10 -cube 2>/dev/null | num cube_ms)"
  done
  add rt.main "$("$BENCH" --scene "$PERF/glscene.json" --raster-passes --runs 5 --threads "$T" 2>&1 | field main)"
  add rt.main_one_tap "$("$BENCH" --scene "$PERF/glscene.json" --raster-passes --runs 5 --threads "$T" \
                         --set lights.0.shadow.pcf_radius=0 2>&1 | field main)"
  add rt.faces "$("$BENCH" --scene "$SCENES/fig15_8_moved_cube.json" --raster-passes --runs 5 --threads "$T" 2>&1 |
                  field reflection)"
done
m() { printf '%s' "${S[$1]:-}" | grep -v '^$' | med; }
# The median over the reps of rep i's ratio $1 / $2.
ratio() {
  paste <(printf '%s' "${S[$1]:-}" | grep -v '^$') <(printf '%s' "${S[$2]:-}" | grep -v '^$') |
    awk '$1 > 0 && $2 > 0 {printf "%.4f\n", $1 / $2}' | med | awk '{printf "%.2f", $1}'
}
row() { printf '%-58s %8s ms  %-34s %8s ms  ratio %s\n' "$1" "$(m "$2")" "$3" "$(m "$4")" "$(ratio "$2" "$4")"; }
echo "machine: $(nproc) cpus, threads $T, reps $REPS, load before $load0, after $(cut -d' ' -f1-3 /proc/loadavg)"
row "main pass, glscene.json (3x3 taps)" rt.main "gl_bench (1 tap, RGBA8)" gl_bench.main
row "main pass, glscene.json with gl_bench's 1 tap" rt.main_one_tap "gl_bench (1 tap, RGBA8)" gl_bench.main
row "main pass, glscene.json (3x3 taps)" rt.main "gl_bench, scene's 3x3 taps" scene_filter.main
row "main pass, glscene.json (3x3 taps)" rt.main "gl_bench, 3x3 taps, RGBA32F" like_ours.main
row "main pass, glscene.json with gl_bench's 1 tap" rt.main_one_tap "gl_bench, 1 tap, RGBA32F" float.main
row "six 256² faces, fig15_8 (lit)" rt.faces "gl_bench -cube (unlit, RGBA8)" gl_bench.cube
row "six 256² faces, fig15_8 (lit)" rt.faces "gl_bench -cube, lit, RGBA32F" like_ours.cube
