# The `rastertruth` Python module (docs/python.md): pybind11 (Debian pybind11-dev) over the same libraries as the
# command, for Debian's python3 (python3-dev, python3-numpy). Installed into Python's platform site-packages.
pybind11_add_module(rastertruth_python MODULE NO_EXTRAS rastertruth_module.cpp)  # NO_EXTRAS: no LTO, as the rest
set_target_properties(rastertruth_python PROPERTIES OUTPUT_NAME rastertruth)
target_link_libraries(rastertruth_python PRIVATE rt_app rastertruth_warnings)
install(TARGETS rastertruth_python LIBRARY DESTINATION ${Python3_SITEARCH})
