// 15.3 environment cube maps, after the chapter's mirror shader: reflected = reflect(normalize(-vPosition),
// normal); textureCube(texUnit0, reflected). Differences: the chapter defines its own reflect(w, n) =
// -w + 2 (w.n) n with w pointing away from the surface (towards the eye); GLSL's built-in reflect(I, N) =
// I - 2 (N.I) N takes the incident direction I = -w, so reflect(-v, n) here is the chapter's reflect(v, n).
// We shade in world space (the chapter in eye space), so v = normalize(eye - p). texture() replaces
// textureCube(); the lookup reads level 0 (textureLod) with the environment's filter, scaled by its intensity.
// HAS_ENVIRONMENT (true or false) is the scene's, compiled in.
uniform samplerCube uEnvironment;
uniform float uEnvironmentIntensity;
uniform vec3 uBackground;

vec3 environment_radiance(vec3 direction) {
    if (!HAS_ENVIRONMENT) return uBackground;
    return uEnvironmentIntensity * textureLod(uEnvironment, direction, 0.0).rgb;
}

vec3 mirror_direction(vec3 p, vec3 n, vec3 eye) {
    vec3 to_eye = eye - p;
    if (dot(to_eye, to_eye) <= 0.0) return n;
    vec3 r = reflect(-normalize(to_eye), n);
    float len = length(r);
    return len > 0.0 ? r / len : n;
}
