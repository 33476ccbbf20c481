// 15.5.2's first pass: depth only, from the light (the chapter's FBO holding "only depth values").
#ifdef VERTEX
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewProjection;
void main() { gl_Position = uViewProjection * vec4(aPosition, 1.0); }
#else
void main() {}
#endif
