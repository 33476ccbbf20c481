// 15.2 normal mapping: the texel's r, g, b read as the normal's coordinates, n = 2 rgb - 1 (glTF's
// normalTexture; the chapter gives no listing). Tangent space: x along T, y along B = cross(N, T) w, z along
// N (core/normal_map.h); object space: the mesh's normal matrix. The map is sampled as stored, not sRGB-decoded.
// MAT_NORMAL_TEXTURE and MAT_OBJECT_SPACE_NORMALS (true or false) are the material's, compiled in.
uniform sampler2D uNormalTexture;
uniform float uNormalScale;
uniform mat3 uObjectNormalMatrix;   // object space -> world space

bool usable(vec3 v) { float l2 = dot(v, v); return l2 > 1e-12 && !isinf(l2) && !isnan(l2); }

vec3 any_perpendicular(vec3 n) {
    vec3 a = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    return normalize(cross(n, a));
}

vec3 tangent_to_world(vec3 n, vec4 t, vec3 m) {
    vec3 o = t.xyz - n * dot(n, t.xyz);
    vec3 T = usable(o) ? normalize(o) : any_perpendicular(n);
    vec3 B = cross(n, T) * (t.w < 0.0 ? -1.0 : 1.0);
    vec3 r = m.x * T + m.y * B + m.z * n;
    return usable(r) ? normalize(r) : n;
}

vec3 mapped_normal(vec3 n, vec4 tangent, vec2 uv) {
    if (!MAT_NORMAL_TEXTURE) return n;
    vec3 m = 2.0 * texture(uNormalTexture, uv).rgb - 1.0;
    m.xy *= uNormalScale;
    if (!usable(m)) return n;
    m = normalize(m);
    if (!MAT_OBJECT_SPACE_NORMALS) return tangent_to_world(n, tangent, m);
    vec3 r = uObjectNormalMatrix * m;
    return usable(r) ? normalize(r) : n;
}
