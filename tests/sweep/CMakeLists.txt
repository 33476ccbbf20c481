# tests of app/sweep/: spec parsing and expansion, the truth-cache rule, the Pareto front, the table's files,
# and `rastertruth sweep` / `sweep-merge` end to end (at tiny resolutions).
rt_add_test(test_sweep
  SOURCES test_sweep_spec.cpp test_pareto.cpp test_sweep_table.cpp test_sweep_cli.cpp
  LIBS rt_app)
target_compile_definitions(test_sweep PRIVATE RT_BINARY="$<TARGET_FILE:rastertruth>")
add_dependencies(test_sweep rastertruth)
