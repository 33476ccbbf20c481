// 15.1 basic texturing, after the chapter's fragment shader: texColor0 = texture2D(uTexUnit0, vTexCoord).
// Differences: GLSL 3.30 core's texture() instead of texture2D(); the texel is the diffuse k_d of chapter 14
// (times the material's diffuse) rather than the fragment's colour. The texture holds our own decoded linear
// texels and mip chain (core/texture.h), uploaded top row first so that v = 0 is the image's top row, as ours.
// The sampler object carries the material's filter and wrap; GL picks the mip level from its own derivatives.
// MAT_DIFFUSE_TEXTURE (true or false) is the material's, compiled in (gl/shader_source.h MaterialVariant).
uniform vec3 uDiffuse;
uniform sampler2D uDiffuseTexture;

vec3 diffuse_albedo(vec2 uv) {
    if (!MAT_DIFFUSE_TEXTURE) return uDiffuse;
    return uDiffuse * texture(uDiffuseTexture, uv).rgb;
}
