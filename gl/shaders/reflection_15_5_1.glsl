// 15.5.1 reflection mapping: the scene rendered into a cube map from the mirror's probe (six 90-degree passes,
// the mirror left out), then looked up as 15.3's environment: textureCube(texUnit0, reflect(...)). Differences
// from the chapter's 15.3 listing: see environment_15_3.glsl (GLSL's reflect(I, N) with I = -v); box_projected
// intersects the reflected ray from the fragment with the proxy box and looks up probe -> that point instead
// (raster/reflection_map.h). Bilinear at level 0, one sample per pixel. BOX_PROJECTED (true or false) is the
// scene's, compiled in.
uniform samplerCube uReflectionMap;
uniform vec3 uProbeCentre;
uniform vec3 uProxyMin;
uniform vec3 uProxyMax;

vec3 reflection_lookup_direction(vec3 p, vec3 r) {
    if (!BOX_PROJECTED) return r;
    if (any(lessThan(p, uProxyMin)) || any(greaterThan(p, uProxyMax))) return r;
    float t = 1.0 / 0.0;
    for (int i = 0; i < 3; ++i) {
        if (r[i] > 0.0) t = min(t, (uProxyMax[i] - p[i]) / r[i]);
        if (r[i] < 0.0) t = min(t, (uProxyMin[i] - p[i]) / r[i]);
    }
    return p + t * r - uProbeCentre;
}

vec3 reflection_map_radiance(vec3 p, vec3 r) {
    return textureLod(uReflectionMap, reflection_lookup_direction(p, r), 0.0).rgb;
}
