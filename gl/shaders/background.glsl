// The background of a view (raster/environment_map.h draw_environment_background): a full-screen triangle
// whose pixels show the environment along their primary ray, found through the inverse of the view's
// P M at the pixel centre (gl_FragCoord, GL's window space), or the background colour. Alpha 0; with WRITE_AOVS
// object id -1.
#ifdef VERTEX
void main() {
    vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    gl_Position = vec4(corner, 0.0, 1.0);
}
#else
uniform mat4 uInverseViewProjection;
uniform vec2 uViewportSize;
layout(location = 0) out vec4 oColour;
#ifdef WRITE_AOVS
layout(location = 1) out vec4 oAux;
layout(location = 2) out vec4 oNormal;
#endif

void main() {
    vec2 ndc = 2.0 * gl_FragCoord.xy / uViewportSize - 1.0;
    vec4 near_point = uInverseViewProjection * vec4(ndc, -1.0, 1.0);
    vec4 far_point = uInverseViewProjection * vec4(ndc, 1.0, 1.0);
    vec3 direction = far_point.xyz / far_point.w - near_point.xyz / near_point.w;
    oColour = vec4(environment_radiance(direction), 0.0);
#ifdef WRITE_AOVS
    oAux = vec4(0.0, -1.0, 0.0, 0.0);
    oNormal = vec4(0.0);
#endif
}
#endif
