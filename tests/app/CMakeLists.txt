rt_add_test(test_app
  SOURCES test_cli.cpp test_masks.cpp test_parity.cpp test_report.cpp test_check.cpp test_chromium.cpp
          test_shadow.cpp test_projector.cpp test_environment.cpp test_normal_mapping.cpp test_reflection.cpp
          test_effects.cpp test_report_prose.cpp test_report_products.cpp test_figures.cpp test_repeat.cpp test_false_pass.cpp test_hostile.cpp test_attribution.cpp test_texture_evaluators.cpp test_run_gates.cpp test_baseline.cpp test_ci_examples.cpp
          test_reference.cpp
  LIBS rt_app OpenImageIO::OpenImageIO)
target_compile_definitions(test_app PRIVATE RT_BINARY="$<TARGET_FILE:rastertruth>")
add_dependencies(test_app rastertruth)
