# bench: rastertruth_bench, a benchmark executable (not a test): primary rays/s of the truth's trace modes on
# the default scene and a generated 1M-triangle sphere, BVH build times, and full render times of both renderers.
add_executable(rastertruth_bench
  bench_main.cpp
  bench_scenes.cpp
  bench_timing.cpp
  bench_raster_scaling.cpp
  bench_compare.cpp
  bench_gl.cpp
  bench_truth_passes.cpp
)
target_link_libraries(rastertruth_bench PRIVATE rt_raster rt_raytrace rt_gl rt_compare embree TBB::tbb CLI11::CLI11 fmt::fmt
                      rastertruth_warnings)
target_compile_definitions(rastertruth_bench PRIVATE RT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
