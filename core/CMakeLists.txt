add_library(rt_core STATIC
  error.cpp
  image.cpp
  image_io.cpp
  exr_header.cpp
  png_chunks.cpp
  texture.cpp
  texture_reference.cpp
  pixel_filter.cpp
  cubemap.cpp
  environment_load.cpp
  scene.cpp
  scene_load.cpp
  scene_schema.cpp
  scene_json.cpp
  json_lines.cpp
  shapes.cpp
  gltf_load.cpp
  gltf_scene.cpp
  obj_load.cpp
  shading.cpp
  shade_quad.cpp
  effect_plan.cpp
  effects.cpp
  memory_reuse.cpp
  machine.cpp
  projector.cpp
  camera_rays.cpp
  tangents.cpp
  normal_map.cpp
  height_field.cpp
  timing.cpp
  input_limits.cpp
  file_names.cpp
  temp_files.cpp
)
target_include_directories(rt_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rt_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE rastertruth_warnings OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader fmt::fmt TBB::tbb)
