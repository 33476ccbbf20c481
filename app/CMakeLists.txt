configure_file(build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/build_info.h @ONLY)
# The suite and report schemas, embedded for `rastertruth schema`; CMake re-runs when either file changes.
file(READ ${PROJECT_SOURCE_DIR}/docs/schema/suite.json RASTERTRUTH_SUITE_SCHEMA)
file(READ ${PROJECT_SOURCE_DIR}/docs/schema/report.json RASTERTRUTH_REPORT_SCHEMA)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/docs/schema/suite.json ${PROJECT_SOURCE_DIR}/docs/schema/report.json)
configure_file(schemas.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/schemas.h @ONLY)

# Everything of the command but main(), so end-to-end tests can call it in-process too.
add_library(rt_app STATIC
  cli.cpp
  cmd_run.cpp
  cmd_render.cpp
  cmd_compare.cpp
  cmd_scenes.cpp
  cmd_sweep.cpp
  cmd_sweep_merge.cpp
  cmd_figures.cpp
  cmd_schema.cpp
  figure_gallery.cpp
  comparison.cpp
  mirror_reach.cpp
  mixed_render.cpp
  attribution.cpp
  decomposed_error.cpp
  reference.cpp
  progress.cpp
  report_html.cpp
  report_prose.cpp
  report_products.cpp
  report_json.cpp
  run_outputs.cpp
  output_lock.cpp
  scene_library.cpp
  scene_options.cpp
  threads.cpp
  threshold_options.cpp
  timing_json.cpp
  metric_flags.cpp
  compare_inputs.cpp
  cmd_check.cpp
  suite_load.cpp
  junit.cpp
  baseline.cpp
  gates.cpp
  isolated.cpp
  gl_renderer.cpp
  gl_run.cpp
  # sweep/: plain data and free functions behind `sweep` and `sweep-merge` (docs/sweep.md)
  sweep/pareto.cpp
  sweep/plot.cpp
  sweep/sweep_merge.cpp
  sweep/sweep_outputs.cpp
  sweep/sweep_plots.cpp
  sweep/sweep_run.cpp
  sweep/sweep_spec.cpp
  sweep/sweep_table.cpp
  sweep/truth_config.cpp
)
target_include_directories(rt_app PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(rt_app
  PUBLIC rt_core rt_raster rt_raytrace rt_gl rt_compare CLI11::CLI11 TBB::tbb
  PRIVATE rastertruth_warnings OpenImageIO::OpenImageIO fmt::fmt)

add_executable(rastertruth main.cpp)
target_link_libraries(rastertruth PRIVATE rt_app rastertruth_warnings)
