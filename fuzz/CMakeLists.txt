# libFuzzer targets (RASTERTRUTH_FUZZ=ON, clang++): one per input path a user controls. scripts/fuzz.sh builds
# and runs them with seed corpora from scenes/, tests and ../shared/data.
function(rt_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE rastertruth_warnings ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

rt_add_fuzzer(fuzz_scene fuzz_scene.cpp rt_core)
rt_add_fuzzer(fuzz_gltf fuzz_gltf.cpp rt_core)
rt_add_fuzzer(fuzz_suite fuzz_suite.cpp rt_app)
rt_add_fuzzer(fuzz_compare fuzz_compare.cpp rt_app)
