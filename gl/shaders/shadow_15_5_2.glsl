// 15.5.2 shadow mapping: a depth pass from each light into a depth texture, then per fragment the point
// projected into the light's image with 15.4's P_s M_s x and its light depth compared with the stored one
// "within a small tolerance". The chapter compares z_t values in its own shader; here the comparison is the
// hardware's: sampler2DShadow (spot, directional) or samplerCubeShadow (point, six faces), GL_LEQUAL against
// a reference depth. The tolerance and normal offset are ShadowMapParams' (core/scene.h), applied to the linear
// depth and turned back into window depth, so each tap compares exactly what raster/shadow_map.cpp compares.
// Filters: none = one GL_NEAREST tap; pcf = (2r+1)^2 GL_NEAREST taps; bilinear = the mean of (2r+1)^2 GL_LINEAR
// taps (the GPU's 2x2 weighted comparison) one texel apart, which a 2D map takes in (r+1)^2 GL_LINEAR taps
// (linear_pcf_2d below; a point light's cube map keeps the (2r+1)^2, whose taps may cross onto other faces).
// The light's first view, its radius r, whether its taps are bilinear and whether it has a normal offset and a
// slope-scaled tolerance (`offset`, `slope`: the parameter is not 0) come as constants from light_visibility()
// (gl/shader_source.cpp), so the tap loops unroll, the view's uniforms are read at a constant index (llvmpipe
// reads a uniform array at a varying index lane by lane) and a light with a constant bias alone computes
// neither the texel width nor tan(theta). A spot or directional light without a normal offset looks up the
// point itself, whose P_s M_s x and light depth are linear in x: the vertex stage computes them, as the
// chapter's shader does (vertex.glsl vShadowClip, vShadowDepth), and the lookup divides the interpolated
// values. Only a directional light's views are orthographic (raster/shadow_map.cpp), so that is a constant.
uniform mat4 uShadowView[NUM_SHADOW_VIEWS];            // M_s per view
uniform mat4 uShadowViewProjection[NUM_SHADOW_VIEWS];  // P_s M_s per view
uniform mat4 uShadowInverse[NUM_SHADOW_VIEWS];         // (P_s M_s)^-1, for a cube map's tap directions
uniform vec4 uShadowFrustum[NUM_SHADOW_VIEWS];         // near, far, texel_slope, size
uniform vec4 uShadowParams[NUM_LIGHTS];                // bias, slope_bias, normal_offset, tap reach
#if NUM_PROJECTED_SHADOWS > 0
INTERP in vec4 vShadowClip[NUM_PROJECTED_SHADOWS];     // vertex.glsl
INTERP in float vShadowDepth[NUM_PROJECTED_SHADOWS];
#endif

float light_depth(int v, vec3 p) { return -(uShadowView[v] * vec4(p, 1.0)).z; }

float texel_width(int v, bool ortho, float depth) {
    return ortho ? uShadowFrustum[v].z : uShadowFrustum[v].z * depth;
}

// Window depth in [0, 1] of linear depth d in view v (GL's glDepthRange(0, 1)).
float window_depth(int v, bool ortho, float d) {
    float n = uShadowFrustum[v].x, f = uShadowFrustum[v].y;
    float z_ndc = ortho ? 2.0 * (d - n) / (f - n) - 1.0 : ((f + n) - 2.0 * n * f / d) / (f - n);
    return 0.5 * z_ndc + 0.5;
}

// GL's cube face of direction d (major axis, ties x over y over z).
int cube_face(vec3 d) {
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0 ? 0 : 1;
    if (a.y >= a.z) return d.y >= 0.0 ? 2 : 3;
    return d.z >= 0.0 ? 4 : 5;
}

vec3 towards_light(int i, vec3 p) {
    if (LIGHT_TYPES[i] == 2) return -uLightDirection[i];
    vec3 d = uLightPosition[i] - p;
    float len = length(d);
    return len > 0.0 ? d / len : vec3(0.0, 1.0, 0.0);
}

// The view of light i (first view `first`; six for a point light, `cube`) that sees p.
int view_for(int i, int first, bool cube, vec3 p) {
    return cube ? first + cube_face(p - uLightPosition[i]) : first;
}

// The lookup of light i at p: view index, the projected point in .xy (NDC) and the reference window depth
// in .z; .w = 0 when the point is outside every view (lit). Written without early returns (selects), which
// llvmpipe runs faster than masked returns.
struct ShadowLookup { int view; vec4 q; };

// Without `offset` (normal_offset 0) q is p and without `slope` (slope_bias 0) the tolerance is the bias, as the
// general expressions give them for a finite texel width. `projected`: p's P_s M_s x and light depth come from
// the vertex stage in clip_p and depth_p (spot, directional without offset; else unused).
ShadowLookup shadow_lookup(int i, int first_view, bool cube, bool offset, bool slope, bool projected, vec4 clip_p,
                           float depth_p, vec3 p, vec3 normal) {
    bool ortho = LIGHT_TYPES[i] == 2;
    vec3 l = towards_light(i, p);
    vec3 n = dot(normal, l) < 0.0 ? -normal : normal;
    int first = view_for(i, first_view, cube, p);
    float texel = offset || slope ? texel_width(first, ortho, max(projected ? depth_p : light_depth(first, p), 0.0)) : 0.0;
    vec3 q = offset ? p + uShadowParams[i].z * texel * n : p;
    int v = offset ? view_for(i, first_view, cube, q) : first;
    vec4 clip = projected ? clip_p : uShadowViewProjection[v] * vec4(q, 1.0);
    vec2 xy = clip.xy / clip.w;
    float d = projected ? depth_p : light_depth(v, q);
    bool outside = !(clip.w > 0.0) || !(abs(xy.x) <= 1.0 && abs(xy.y) <= 1.0) || d < uShadowFrustum[v].x;
    float cos_theta = clamp(dot(n, l), 1e-4, 1.0);
    float tan_theta = min(sqrt(1.0 - cos_theta * cos_theta) / cos_theta, 20.0);
    float tolerance = slope ? uShadowParams[i].x + uShadowParams[i].y * texel * tan_theta * uShadowParams[i].w
                            : uShadowParams[i].x;
    return ShadowLookup(v, outside ? vec4(0.0) : vec4(xy, window_depth(v, ortho, d - tolerance), 1.0));
}

// Texture coordinate of tap (dx, dy) texels from the point: GL_NEAREST taps at the centres of the texels
// raster/shadow_map.cpp reads (floor of the texel position, counted from the top row), GL_LINEAR taps offset.
vec2 tap_st(vec2 xy, float size, int dx, int dy, bool linear) {
    vec2 texel = vec2(0.5 * (xy.x + 1.0), 0.5 * (1.0 - xy.y)) * size;
    vec2 t = linear ? texel + vec2(dx, dy) : floor(texel) + vec2(dx, dy) + 0.5;
    return vec2(t.x / size, 1.0 - t.y / size);
}

// One axis of the (2r+1) GL_LINEAR taps one texel apart from texel position t (texel centres at k + 0.5): together
// they weigh the 2r+2 texels from b - r (b = floor(t - 0.5), f = t - 0.5 - b) by 1 - f, 1, ..., 1, f. Pair k of
// them (texels b - r + 2k and the next) is one GL_LINEAR tap at b - r + 2k + 0.5 + a with a = w1 / (w0 + w1),
// weighted w0 + w1. Returns that tap's position in .x and its weight in .y.
vec2 linear_pair(float t, int r, int k) {
    float b = floor(t - 0.5), f = t - 0.5 - b;
    float w0 = k == 0 ? 1.0 - f : 1.0, w1 = k == r ? f : 1.0;
    return vec2(b - float(r) + float(2 * k) + 0.5 + w1 / (w0 + w1), w0 + w1);
}

// The mean of the (2r+1)^2 GL_LINEAR taps of tap_st(..., true) in (r+1)^2 GL_LINEAR taps (linear_pair): the same
// texels with the same weights, up to the hardware's rounding of its filter weights.
float linear_pcf_2d(sampler2DShadow map, vec2 xy, float size, int r, float reference) {
    vec2 texel = vec2(0.5 * (xy.x + 1.0), 0.5 * (1.0 - xy.y)) * size;
    float sum = 0.0;
    for (int ky = 0; ky <= r; ++ky) {
        vec2 y = linear_pair(texel.y, r, ky);
        for (int kx = 0; kx <= r; ++kx) {
            vec2 x = linear_pair(texel.x, r, kx);
            sum += x.y * y.y * texture(map, vec3(x.x / size, 1.0 - y.x / size, reference));
        }
    }
    return sum / float((2 * r + 1) * (2 * r + 1));
}

// The mean of the (2r+1)^2 taps of tap_st at -r..r.
float taps_2d(sampler2DShadow map, vec2 xy, float size, int r, bool linear, float reference) {
    float sum = 0.0;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
            sum += texture(map, vec3(tap_st(xy, size, dx, dy, linear), reference));
    return sum / float((2 * r + 1) * (2 * r + 1));
}

// Light i's visibility at p (spot, directional): its view `view`, taps at -r..r, bilinear when `linear` (one
// GL_LINEAR tap at the point for r = 0, else linear_pcf_2d), `projected` as in shadow_lookup.
float shadow_2d(sampler2DShadow map, int i, int view, int r, bool linear, bool offset, bool slope, bool projected,
                vec4 clip_p, float depth_p, vec3 p, vec3 normal) {
    ShadowLookup s = shadow_lookup(i, view, false, offset, slope, projected, clip_p, depth_p, p, normal);
    float size = uShadowFrustum[view].w;
    float lit = linear && r > 0 ? linear_pcf_2d(map, s.q.xy, size, r, s.q.z) : taps_2d(map, s.q.xy, size, r, linear, s.q.z);
    return s.q.w == 0.0 ? 1.0 : lit;
}

// Light i's visibility at p (point): six views from `first_view`, taps at -r..r, bilinear when `linear`.
float shadow_cube(samplerCubeShadow map, int i, int first_view, int r, bool linear, bool offset, bool slope,
                  vec3 p, vec3 normal) {
    ShadowLookup s = shadow_lookup(i, first_view, true, offset, slope, false, vec4(0.0), 0.0, p, normal);
    mat4 inverse = uShadowInverse[s.view];  // read once: the face index varies per fragment
    float sum = 0.0;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            vec2 st = tap_st(s.q.xy, uShadowFrustum[first_view].w, dx, dy, linear);
            vec4 world = inverse * vec4(2.0 * st - 1.0, 0.0, 1.0);
            sum += texture(map, vec4(world.xyz / world.w - uLightPosition[i], s.q.z));
        }
    return s.q.w == 0.0 ? 1.0 : sum / float((2 * r + 1) * (2 * r + 1));
}
