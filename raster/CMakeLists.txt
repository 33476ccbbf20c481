# raster: the software rasterizer of chapter 13's pipeline with section 15.1's texture mapping.
# One concern per file: vertex stage, homogeneous clipping, triangle setup, tiles, rasterization (fill rule,
# quads, depth), interpolation of varyings, the shading stage and its per-fragment hooks.
add_library(rt_raster STATIC
  vertex_stage.cpp
  clip.cpp
  setup.cpp
  assembly.cpp
  tiles.cpp
  rasterize.cpp
  interpolate.cpp
  quad_fragments.cpp
  fragment.cpp
  shadow_map.cpp
  projector.cpp
  exact_normals.cpp
  environment_map.cpp
  reflection_map.cpp
  texture_footprint.cpp
  pipeline.cpp
  raster.cpp
)
target_include_directories(rt_raster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rt_raster
  PUBLIC rt_core
  PRIVATE TBB::tbb rastertruth_warnings)
