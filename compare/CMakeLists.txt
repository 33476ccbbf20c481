# compare: per-pixel error between a reference (the ray tracer) and a test image (the rasterizer):
# idiff-compatible metrics, the absolute error image, fixed-scale heat maps through OIIO's colour maps, SSIM,
# LDR-FLIP, the shift-tolerant error, the HDR-aware metrics (relative MSE, log RMSE, tone-mapped SSIM,
# HDR-FLIP), and pass/warn/fail thresholds.
add_library(rt_compare STATIC
  size_mismatch.cpp
  metrics.cpp
  error_image.cpp
  heatmap.cpp
  ssim.cpp
  row_filter.cpp
  flip.cpp
  shift_tolerant.cpp
  pair_metrics.cpp
  thresholds.cpp
  metric_table.cpp
  tone_map.cpp
  hdr_flip.cpp
  relative_error.cpp
)
target_include_directories(rt_compare PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rt_compare
  PUBLIC rt_core
  PRIVATE rastertruth_warnings OpenImageIO::OpenImageIO fmt::fmt TBB::tbb)
# No fused multiply-add: every metric rounds each product and sum on its own, on every instruction set
# (row_filter.cpp has AVX2 copies of its loops), so the values are the same bits everywhere.
target_compile_options(rt_compare PRIVATE -ffp-contract=off)
