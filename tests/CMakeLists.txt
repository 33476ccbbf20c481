include(Catch)

# One Catch2 main shared by every test executable.
add_library(rt_catch_main OBJECT catch_main.cpp)
target_link_libraries(rt_catch_main PUBLIC Catch2::Catch2)

# rt_add_test(NAME SOURCES... LIBS ...): a test executable per folder, each TEST_CASE a ctest test.
# Tests find ../shared/data through RT_SHARED_DATA and skip with a message when it is absent.
function(rt_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:rt_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 rastertruth_warnings ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    RT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} TEST_PREFIX "${name}: ")
endfunction()

add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(raytrace)
add_subdirectory(compare)
add_subdirectory(app)
add_subdirectory(sweep)
add_subdirectory(gl)
