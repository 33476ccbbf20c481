cmake_minimum_required(VERSION 3.25)
project(rastertruth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every dependency is a Debian 12 package, found here; nothing is downloaded.
find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian 12's OpenImageIO config names /usr/include/opencv4 as an include directory although OpenCV is only
# an optional plugin dependency; without libopencv-dev that folder is absent and CMake refuses the target.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_includes EXCLUDE REGEX "opencv4")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)  # Debian libtinyobjloader-dev: OBJ files as objects and scenes
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Catch2 2 REQUIRED)

# Warnings for project code only (dependencies are included as SYSTEM by their imported targets).
add_library(rastertruth_warnings INTERFACE)
target_compile_options(rastertruth_warnings INTERFACE -Wall -Wextra)

# -DRASTERTRUTH_SANITIZE=address,undefined: every target (tests included) built with those sanitizers, for
# `scripts/test.sh --sanitize` (its own build folder). Errors abort, so CTest counts them as failures.
set(RASTERTRUTH_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
if(RASTERTRUTH_SANITIZE)
  # -g1: line tables, all a sanitizer report needs for file:line, at a fraction of -g's compile time
  add_compile_options(-fsanitize=${RASTERTRUTH_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${RASTERTRUTH_SANITIZE})
endif()

# -DRASTERTRUTH_FUZZ=ON (with clang++): libFuzzer targets in fuzz/, run by scripts/fuzz.sh.
option(RASTERTRUTH_FUZZ "Build the libFuzzer targets (needs clang++)" OFF)
if(RASTERTRUTH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Version and commit, recorded in every report for reproducibility.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE RASTERTRUTH_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT RASTERTRUTH_COMMIT)
  set(RASTERTRUTH_COMMIT "unknown")
endif()

# The Python module (python/, docs/python.md) links the same static libraries as the command, so they are built
# as position-independent code; -fno-semantic-interposition lets GCC inline and call within them as it does in a
# PIE build. Not with the fuzzers' or sanitizers' builds (a sanitized module cannot be loaded by python3).
option(RASTERTRUTH_PYTHON "Build the rastertruth Python module (pybind11-dev, python3-dev)" ON)
if(RASTERTRUTH_PYTHON AND NOT RASTERTRUTH_FUZZ AND NOT RASTERTRUTH_SANITIZE)
  if(NOT DEFINED Python3_ROOT_DIR)
    set(Python3_ROOT_DIR /usr)  # Debian's python3, where python3-numpy and python3-pytest are installed
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
  set(RASTERTRUTH_WITH_PYTHON ON)
endif()

add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(raytrace)
add_subdirectory(gl)
add_subdirectory(compare)
add_subdirectory(app)
add_subdirectory(bench)
if(RASTERTRUTH_WITH_PYTHON)
  add_subdirectory(python)
endif()

if(RASTERTRUTH_FUZZ)
  add_subdirectory(fuzz)
else()
  enable_testing()
  add_subdirectory(tests)
endif()
