// 15.4 projector texture mapping, after the chapter's shaders: the vertex shader passes
// vTexCoord = uSProjMatrix * uSModelViewMatrix * aVertex (with B = translate(0.5) scale(0.5) folded in), and the
// fragment shader divides by w per fragment: texture2DProj(vTexUnit0, pTexCoord). Differences: textureProj()
// (GLSL 3.30's texture2DProj) with (x_t w_t, w_t - y_t w_t, w_t), since our image's v = 1 - y_t (row 0 at the
// top); points with w_t <= 0 get nothing unless back_projection; outside [0,1]^2 is black (a black border,
// core/projector.h). per_vertex divides at the vertices (vertex.glsl) and interpolates the quotient, the error
// the chapter warns about. The colour feeds chapter 14's diffuse term of a point light at the projector.
// per_vertex and back_projection are the projector's settings, passed as constants (gl/shader_source.cpp).
uniform sampler2D uProjectorImage[NUM_PROJECTORS];
uniform vec3 uProjectorPosition[NUM_PROJECTORS];
uniform float uProjectorIntensity[NUM_PROJECTORS];

float inside_unit_square(vec2 st) { return all(greaterThanEqual(st, vec2(0.0))) && all(lessThanEqual(st, vec2(1.0))) ? 1.0 : 0.0; }

vec3 projected_texel(sampler2D image, vec4 q, vec2 st_per_vertex, bool per_vertex, bool back_projection) {
    if (!(q.w > 0.0) && !(back_projection && q.w != 0.0)) return vec3(0.0);
    vec2 st = per_vertex ? st_per_vertex : q.xy / q.w;
    if (per_vertex) return inside_unit_square(st) * textureLod(image, vec2(st.x, 1.0 - st.y), 0.0).rgb;
    return inside_unit_square(st) * textureProj(image, vec3(q.x, q.w - q.y, q.w)).rgb;
}

vec3 projector_light(vec3 p, vec3 n, vec3 kd, vec3 projected, int j) {
    if (projected == vec3(0.0)) return vec3(0.0);
    vec3 d = uProjectorPosition[j] - p;
    float dist2 = max(dot(d, d), 1e-12);
    float n_dot_l = dot(n, d) / sqrt(dist2);
    return n_dot_l > 0.0 ? kd * (uProjectorIntensity[j] * n_dot_l / dist2) * projected : vec3(0.0);
}
