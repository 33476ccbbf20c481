# tests of raytrace/: Embree hits against closed forms (sphere, triangle), ray differentials and texture lod,
# the primary-ray convention, the truth's AOVs and counters, the shadow boundary and silhouette masks, thread-count
# independence, 15.1's texture masks, reflected rays in packets against one at a time.
rt_add_test(test_raytrace
  SOURCES test_embree_hits.cpp test_ray_differentials.cpp test_render_truth.cpp test_masks.cpp test_texture_masks.cpp
          test_supersampled.cpp test_reflection_rays.cpp
  LIBS rt_raytrace embree TBB::tbb)
