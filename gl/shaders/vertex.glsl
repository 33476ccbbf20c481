// Vertex stage of every pass, after the chapter's 15.1 vertex shader (uProjMatrix * uModelViewMatrix * aVertex,
// aTexCoord passed on as vTexCoord). Differences: our meshes are stored in world space, so one
// uViewProjection (P M, GL conventions) takes them to clip space; the world position, normal and tangent are
// passed on for chapter 14's shading, and for 15.4 the projector's B P_s M_s x as a vec4 varying (the chapter's
// vTexCoord = uSProjMatrix * uSModelViewMatrix * aVertex), or, for the per-vertex division the chapter warns
// about, its quotient; for 15.5.2's lights without a normal offset the point's P_s M_s x and light depth, as the
// chapter's shadow-mapping vertex shader passes its shadow coordinates on. INTERP is `noperspective` for affine
// interpolation (13.3), else empty.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoord;
layout(location = 3) in vec4 aTangent;

uniform mat4 uViewProjection;

INTERP out vec3 vWorld;
INTERP out vec3 vNormal;
INTERP out vec2 vTexCoord;
INTERP out vec4 vTangent;
#if NUM_PROJECTORS > 0
uniform mat4 uProjectorMatrix[NUM_PROJECTORS];  // B P_s M_s (core/projector.h)
INTERP out vec4 vProjected[NUM_PROJECTORS];       // (x_t w_t, y_t w_t, z_t w_t, w_t)
INTERP out vec2 vProjectedST[NUM_PROJECTORS];     // per_vertex: (x_t, y_t) divided here
#endif
#if NUM_PROJECTED_SHADOWS > 0
uniform mat4 uShadowView[NUM_SHADOW_VIEWS];            // M_s per view
uniform mat4 uShadowViewProjection[NUM_SHADOW_VIEWS];  // P_s M_s per view
INTERP out vec4 vShadowClip[NUM_PROJECTED_SHADOWS];    // P_s M_s x of view PROJECTED_SHADOW_VIEWS[k]
INTERP out float vShadowDepth[NUM_PROJECTED_SHADOWS];  // its light depth -(M_s x).z
#endif

void main() {
    vWorld = aPosition;
    vNormal = aNormal;
    vTexCoord = aTexCoord;
    vTangent = aTangent;
#if NUM_PROJECTORS > 0
    for (int j = 0; j < NUM_PROJECTORS; ++j) {
        vProjected[j] = uProjectorMatrix[j] * vec4(aPosition, 1.0);
        vProjectedST[j] = vProjected[j].xy / vProjected[j].w;
    }
#endif
#if NUM_PROJECTED_SHADOWS > 0
    for (int k = 0; k < NUM_PROJECTED_SHADOWS; ++k) {
        vShadowClip[k] = uShadowViewProjection[PROJECTED_SHADOW_VIEWS[k]] * vec4(aPosition, 1.0);
        vShadowDepth[k] = -(uShadowView[PROJECTED_SHADOW_VIEWS[k]] * vec4(aPosition, 1.0)).z;
    }
#endif
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
