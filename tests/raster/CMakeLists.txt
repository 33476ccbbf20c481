# tests of raster/: clipping, perspective-correct and affine varyings against closed forms, the fill rule,
# the depth test, texture LOD from quads, quads four lanes at once, thread independence, counters and hard cases.
rt_add_test(test_raster
  SOURCES
    test_clip.cpp
    test_interpolation.cpp
    test_fill_rule.cpp
    test_depth.cpp
    test_lod.cpp
    test_threads.cpp
    test_counters.cpp
    test_shadow_map.cpp
    test_reflection_map.cpp
    test_quad_fragments.cpp
    test_output_image.cpp
  LIBS rt_raster TBB::tbb)
