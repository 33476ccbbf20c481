// The fragment stage of the main pass and of the reflection cube faces: the shading normal (interpolated,
// normal-mapped, facing the viewer for double-sided materials), chapter 14's shading with the plan's
// techniques, mirrors reflecting the environment (15.3) or their reflection map (15.5.1). Writes linear RGB
// with alpha 1, and with WRITE_AOVS the AOVs eye depth, object id, uv and the world normal (RGBA32F targets). The MAT_*
// switches (true or false) are the drawn material's, compiled in (gl/shader_source.h MaterialVariant): llvmpipe
// runs both sides of a branch on a uniform, so a switch left to a uniform would cost every fragment both paths.
INTERP in vec3 vWorld;
INTERP in vec3 vNormal;
INTERP in vec2 vTexCoord;
INTERP in vec4 vTangent;

uniform vec3 uEye;
uniform mat4 uView;
uniform vec3 uReflectance;
uniform float uObjectId;

layout(location = 0) out vec4 oColour;
#ifdef WRITE_AOVS
layout(location = 1) out vec4 oAux;     // eye depth, object id, u, v
layout(location = 2) out vec4 oNormal;  // world normal xyz
#endif

vec3 normalize_or(vec3 v, vec3 fallback) {
    float l2 = dot(v, v);
    return l2 > 1e-30 && !isinf(l2) ? v / sqrt(l2) : fallback;
}

// The triangle's counter-clockwise front normal from the window-space derivatives of the position (GL's
// window y runs up, so cross(dFdx, dFdy) faces the viewer).
vec3 face_normal(vec3 p) {
    vec3 towards = normalize_or(cross(dFdx(p), dFdy(p)), normalize_or(uEye - p, vec3(0.0, 0.0, 1.0)));
    return gl_FrontFacing ? towards : -towards;
}

vec3 shading_normal(vec3 p) {
    vec3 n = MAT_VERTEX_NORMALS ? normalize_or(vNormal, face_normal(p)) : face_normal(p);
#ifdef HAS_NORMAL_MAP
    vec3 mapped = mapped_normal(n, vTangent, vTexCoord);
#else
    vec3 mapped = n;
#endif
    return MAT_DOUBLE_SIDED && dot(n, uEye - p) < 0.0 ? -mapped : mapped;
}

vec3 mirror_radiance(vec3 p, vec3 n) {
    vec3 r = mirror_direction(p, n, uEye);
#ifdef HAS_REFLECTION
    if (MAT_REFLECTION_MAP) return uReflectance * reflection_map_radiance(p, r);
#endif
    return uReflectance * environment_radiance(r);
}

void main() {
    vec3 p = vWorld;
    vec3 n = shading_normal(p);
    vec3 colour;
    if (MAT_MIRROR) {
        colour = mirror_radiance(p, n);
    } else {
        vec3 kd = diffuse_albedo(vTexCoord);
        colour = shade(p, n, kd, uEye) + all_projector_light(p, n, kd);
    }
    oColour = vec4(colour, 1.0);
#ifdef WRITE_AOVS
    oAux = vec4(-(uView * vec4(p, 1.0)).z, uObjectId, vTexCoord);
    oNormal = vec4(n, 0.0);
#endif
}
