# compare: per-pixel error between a reference (the ray tracer) and a test image (the rasterizer):
# idiff-compatible metrics, the absolute error image, and fixed-scale heat maps through OIIO's colour maps.
add_library(rt_compare STATIC
  size_mismatch.cpp
  metrics.cpp
  error_image.cpp
  heatmap.cpp
)
target_include_directories(rt_compare PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rt_compare
  PUBLIC rt_core
  PRIVATE rastertruth_warnings OpenImageIO::OpenImageIO fmt::fmt)
