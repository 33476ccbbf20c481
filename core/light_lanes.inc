// shade()'s lighting (shading.cpp: the ambient term, then each light's Blinn-Phong term times its visibility,
// chapter 14) at one lane width, written once and compiled twice in shade_quad.cpp: in namespace light4 with 4
// lanes (one quad's points: baseline x86-64, or the AVX2 clone of a target_clones caller) and in light8 with 8 lanes
// (two quads of one material, every function built for AVX2, core/lanes8.h). Each lane does shade()'s float
// operations in the same order (GCC's vector extensions, nothing contracted), so both widths give shade()'s bits.
// Not a header: it reads what the including namespace defines first,
//   F, I, V, width     float lanes, int lanes, Vec3 lanes, and their lane count (4 or 8);
//   RT_LIGHT_LANES     the attributes of every function here (always inline; built for AVX2 at 8 lanes);
//   splat(float), splat(glm::vec3), no_lane, sqrt_lanes, dot             the width's primitives.
// (Templates over the lane type cannot do this: see raster/shadow_lanes.inc.)

// glm::normalize per lane: v * (1 / sqrt(v . v)).
RT_LIGHT_LANES V normalize(const V& v) {
    F inv = 1.0f / sqrt_lanes(dot(v, v));
    return {v.x * inv, v.y * inv, v.z * inv};
}

struct Incidence {
    V l;  // unit direction towards the light
    V E;  // irradiance on a surface facing the light, linear RGB
};

// shading.cpp spot_factor per lane.
RT_LIGHT_LANES F spot_factor(const Light& light, const V& l) {
    float cos_outer = std::cos(glm::radians(light.outer_cone_deg));
    float cos_inner = std::cos(glm::radians(light.inner_cone_deg));
    glm::vec3 d = light.direction;
    F cd = (-l.x) * d.x + (-l.y) * d.y + (-l.z) * d.z;
    F t = (cd - cos_outer) / std::max(cos_inner - cos_outer, 1e-4f);
    t = t < 0.0f ? splat(0.0f) : (1.0f < t ? splat(1.0f) : t);  // std::clamp(t, 0, 1)
    return t * t;
}

// shading.cpp incidence per lane.
RT_LIGHT_LANES Incidence incidence(const Light& light, const V& p) {
    glm::vec3 radiance = light.intensity * light.color;
    if (light.type == LightType::directional) return {splat(-light.direction), splat(radiance)};
    V d{light.position.x - p.x, light.position.y - p.y, light.position.z - p.z};
    F dist2 = dot(d, d);
    dist2 = dist2 < 1e-12f ? splat(1e-12f) : dist2;  // std::max(dist2, 1e-12f)
    F len = sqrt_lanes(dist2);
    V l{d.x / len, d.y / len, d.z / len};
    F s = (light.type == LightType::spot ? spot_factor(light, l) : splat(1.0f)) / dist2;
    return {l, {radiance.x * s, radiance.y * s, radiance.z * s}};
}

// shading.cpp specular_term per lane; the power (glibc's powf, lane by lane) only in the `lit` lanes (the others
// are not added).
RT_LIGHT_LANES V specular_term(const Material& m, bool specular, const V& n, const V& l, const V& v, I lit) {
    if (!specular) return splat(glm::vec3(0.0f));
    V h = normalize({l.x + v.x, l.y + v.y, l.z + v.z});
    F n_dot_h = dot(n, h);
    F base = 0.0f < n_dot_h ? n_dot_h : splat(0.0f);  // std::max(0.0f, n . h)
    F power = splat(0.0f);
    for (int k = 0; k < width; ++k)
        if (lit[k]) power[k] = std::pow(base[k], m.shininess);
    return {m.specular.x * power, m.specular.y * power, m.specular.z * power};
}

// Light i's visibility factors of the points, point k's at light_visibility[k * lights + i].
RT_LIGHT_LANES F visibility_of(std::span<const float> light_visibility, std::size_t lights, std::size_t i) {
    if (light_visibility.empty()) return splat(1.0f);
    F v;
    for (std::size_t k = 0; k < std::size_t(width); ++k) v[k] = light_visibility[k * lights + i];
    return v;
}

// color += visibility * E * (k_d max(0, n.l) + specular) in the lanes where shade() adds light i; `specular`
// whether m has a specular colour (else v is not read).
RT_LIGHT_LANES void add_light(const Scene& scene, const Material& m, bool specular, std::size_t i, F visibility,
                              const V& p, const V& n, const V& v, const V& kd, V& color) {
    I lit = ~(visibility <= 0.0f);  // shade() skips a light where visibility <= 0, and then where n.l <= 0
    if (no_lane(lit)) return;
    Incidence in = incidence(scene.lights[i], p);
    F n_dot_l = dot(n, in.l);
    lit &= ~(n_dot_l <= 0.0f);
    if (no_lane(lit)) return;
    V s = specular_term(m, specular, n, in.l, v, lit);
    color.x = lit ? color.x + (visibility * in.E.x) * (kd.x * n_dot_l + s.x) : color.x;
    color.y = lit ? color.y + (visibility * in.E.y) * (kd.y * n_dot_l + s.y) : color.y;
    color.z = lit ? color.z + (visibility * in.E.z) * (kd.z * n_dot_l + s.z) : color.z;
}

// shade()'s ambient and lights at points p (world space) with unit normals n of material m and diffuse colours kd,
// seen from `eye` (world space; only read where m has a specular colour). light_visibility as visibility_of's, or
// empty (every light visible).
RT_LIGHT_LANES V ambient_and_lights(const Scene& scene, const Material& m, const V& kd, const V& p, const V& n,
                                    const V& eye, std::span<const float> light_visibility) {
    const bool specular = m.specular != glm::vec3(0.0f);  // else, as in shade(), no view direction is needed
    V v = specular ? normalize({eye.x - p.x, eye.y - p.y, eye.z - p.z}) : splat(glm::vec3(0.0f));
    glm::vec3 a = scene.ambient;
    V color{a.x * kd.x, a.y * kd.y, a.z * kd.z};
    std::size_t lights = scene.lights.size();
    for (std::size_t i = 0; i < lights; ++i)
        add_light(scene, m, specular, i, visibility_of(light_visibility, lights, i), p, n, v, kd, color);
    return color;
}
