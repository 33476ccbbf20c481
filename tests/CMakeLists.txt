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

# docs/schema/*.json against every shipped scene and suite and a fresh report, with Debian's python3 and its
# python3-jsonschema (skipped, exit 77, when the module is missing).
if(NOT DEFINED Python3_ROOT_DIR)
  set(Python3_ROOT_DIR /usr)  # Debian's interpreter, where python3-jsonschema is installed, before any other
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME "schemas: docs/schema validates every shipped scene, suite and a fresh report"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_schemas.py
                   $<TARGET_FILE:rastertruth> ${PROJECT_SOURCE_DIR})
  set_tests_properties("schemas: docs/schema validates every shipped scene, suite and a fresh report"
                       PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The Python module (python/) with Debian's pytest: its numbers against the command's report.json, its errors,
# the GIL, and examples/notebook.py.
if(TARGET rastertruth_python)
  add_test(NAME "python: the module gives the command's numbers and messages, and the notebook example runs"
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties("python: the module gives the command's numbers and messages, and the notebook example runs"
                       PROPERTIES ENVIRONMENT
                       "PYTHONPATH=$<TARGET_FILE_DIR:rastertruth_python>;RT_BINARY=$<TARGET_FILE:rastertruth>;RT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
