# gl: the third renderer, chapter 15's techniques as GLSL through OpenGL 3.3 core on EGL without a window
# (Mesa's llvmpipe where there is no GPU). Needed at build time; at run time only `--renderer gl` needs a display.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

file(GLOB RT_GL_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
string(REPLACE ";" "|" RT_GL_SHADER_LIST "${RT_GL_SHADERS}")
set(RT_GL_SHADERS_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/shaders.inc)
add_custom_command(
  OUTPUT ${RT_GL_SHADERS_INC}
  COMMAND ${CMAKE_COMMAND} "-DFILES=${RT_GL_SHADER_LIST}" -DOUTPUT=${RT_GL_SHADERS_INC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${RT_GL_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding the GLSL shaders"
  VERBATIM)

add_library(rt_gl STATIC
  context.cpp
  limits.cpp
  program.cpp
  shader_source.cpp
  resources.cpp
  draw.cpp
  render_gl.cpp
  ${RT_GL_SHADERS_INC}
)
target_include_directories(rt_gl PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(rt_gl
  PUBLIC rt_core
  PRIVATE rt_raster OpenGL::OpenGL OpenGL::EGL fmt::fmt rastertruth_warnings)
