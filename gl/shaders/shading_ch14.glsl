// Chapter 14's shading (core/shading.h): ambient k_d plus, per light, visibility * E * (k_d max(0, n.l)
// + k_s max(0, n.h)^s), E = intensity * colour / d^2 (spot: times glTF's cone falloff). The chapter's listings
// return the texture colour alone; Figure 15.4's "diffuse lighting equation added to the fragment shader" is
// this function. light_visibility() is 15.5.2's shadow lookup, or 1 without shadows. LIGHT_COUNT is the scene's
// number of lights and LIGHT_TYPES[i] each one's type (0 point, 1 spot, 2 directional), compiled in, so that the loop unrolls and every light's uniforms are read at a constant index
// (llvmpipe reads a uniform array at a varying index lane by lane). A light that does not reach the point adds
// nothing through a select rather than a `continue`: llvmpipe runs every fragment through both anyway, and the
// masked control flow costs it more than the select. MAT_SPECULAR (the material's k_s is not 0, compiled in)
// skips the power where k_s = 0 would multiply it away, as core/shading.h does.
uniform vec3 uLightPosition[NUM_LIGHTS];   // world space
uniform vec3 uLightDirection[NUM_LIGHTS];  // unit, the way the light travels
uniform vec3 uLightRadiance[NUM_LIGHTS];   // intensity * colour, linear RGB
uniform vec2 uLightCones[NUM_LIGHTS];      // cos(outer), cos(inner)
uniform vec3 uAmbient;
uniform vec3 uSpecular;
uniform float uShininess;

float light_visibility(int i, vec3 p, vec3 n);

float spot_factor(int i, vec3 l) {
    float cd = dot(-l, uLightDirection[i]);
    float t = clamp((cd - uLightCones[i].x) / max(uLightCones[i].y - uLightCones[i].x, 1e-4), 0.0, 1.0);
    return t * t;
}

// Unit direction towards light i in .xyz, its irradiance factor (falloff / d^2) in .w.
vec4 incidence(int i, vec3 p) {
    if (LIGHT_TYPES[i] == 2) return vec4(-uLightDirection[i], 1.0);
    vec3 d = uLightPosition[i] - p;
    float dist2 = max(dot(d, d), 1e-12);
    vec3 l = d / sqrt(dist2);
    float falloff = LIGHT_TYPES[i] == 1 ? spot_factor(i, l) : 1.0;
    return vec4(l, falloff / dist2);
}

vec3 shade(vec3 p, vec3 n, vec3 kd, vec3 eye) {
    vec3 v = normalize(eye - p);
    vec3 colour = uAmbient * kd;
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        float visibility = light_visibility(i, p, n);
        vec4 in_l = incidence(i, p);
        float n_dot_l = dot(n, in_l.xyz);
        vec3 h = normalize(in_l.xyz + v);
        vec3 specular = MAT_SPECULAR ? uSpecular * pow(max(0.0, dot(n, h)), uShininess) : vec3(0.0);
        vec3 reached = visibility * uLightRadiance[i] * in_l.w * (kd * n_dot_l + specular);
        colour += visibility > 0.0 && n_dot_l > 0.0 ? reached : vec3(0.0);
    }
    return colour;
}
