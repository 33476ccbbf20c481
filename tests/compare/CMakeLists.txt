# tests of compare/: metrics against idiff's analytic case and closed forms, the error image, heat maps, the
# HDR-aware metrics against hand-computed values and NVIDIA's FLIP tool.
rt_add_test(test_compare
  SOURCES test_metrics.cpp test_error_image.cpp test_heatmap.cpp test_flip.cpp test_ssim.cpp test_thresholds.cpp
    test_shift.cpp test_metric_table.cpp test_hdr_metrics.cpp
  LIBS rt_compare)
