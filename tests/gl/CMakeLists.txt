# tests of gl/: every shipped scene under gl against the software raster, each technique's own effect, thread
# independence on llvmpipe, the exit codes of a missing display, of shaders that do not build and of sizes beyond
# the GL's limits (and the limit checks against made-up limits), the counters a run reports. Each test that needs
# a context skips with a WARN when no EGL display can be made.
rt_add_test(test_gl
  SOURCES test_gl_parity.cpp test_gl_techniques.cpp test_gl_command.cpp test_gl_limits.cpp
  LIBS rt_gl rt_raster rt_raytrace rt_compare)
target_include_directories(test_gl PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/app)
target_compile_definitions(test_gl PRIVATE RT_BINARY="$<TARGET_FILE:rastertruth>")
add_dependencies(test_gl rastertruth)
