# raytrace: the ground truth. An Embree 3 scene built from the Scene's triangles, primary rays through the
# shared pixel centres in coherent packets, ray differentials for the texture footprint, and the same shading.
add_library(rt_raytrace STATIC
  double_lanes.cpp
  embree_scene.cpp
  primary_rays.cpp
  ray_differentials.cpp
  hit.cpp
  shade_hits.cpp
  shadow_rays.cpp
  projector_rays.cpp
  projector_ray_evaluator.cpp
  reflection_rays.cpp
  reflection_ray_evaluator.cpp
  raytrace.cpp
  truth_setup.cpp
  supersampled.cpp
  silhouette_mask.cpp
  texture_masks.cpp
  texture_footprint_evaluator.cpp
)
target_include_directories(rt_raytrace PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rt_raytrace
  PUBLIC rt_core
  PRIVATE embree TBB::tbb rastertruth_warnings)
# The AVX-512 paths of double_lanes.h must round as the SSE2 paths do: no fused multiply-add contractions.
target_compile_options(rt_raytrace PRIVATE -ffp-contract=off)
