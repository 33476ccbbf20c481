# tests of core/: image I/O, scene loading (JSON, overrides, validation, built-in shapes), glTF, texture sampling and
# shading (per point and per quad), normal mapping (decoding, tangents, baked height fields), OBJ.
rt_add_test(test_core
  SOURCES test_image_io.cpp test_scene_load.cpp test_gltf.cpp test_obj.cpp test_texture.cpp test_texture_reference.cpp test_cubemap.cpp
          test_environment_load.cpp test_normal_map.cpp test_reflection_params.cpp test_timing.cpp
          test_shade_quad.cpp test_pixel_filter.cpp
  LIBS rt_core)
