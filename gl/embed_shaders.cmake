# FILES: the paths separated by "|". Writes OUTPUT: one C++ initializer {"file name", R"glsl(contents)glsl"} per GLSL file in FILES, so the binary
# carries its shaders (run at build time by gl/CMakeLists.txt).
set(_text "// Generated from gl/shaders/*.glsl by gl/embed_shaders.cmake; do not edit.\n")
string(REPLACE "|" ";" _files "${FILES}")
foreach(_file ${_files})
  get_filename_component(_name ${_file} NAME)
  file(READ ${_file} _contents)
  string(APPEND _text "{\"${_name}\", R\"glsl(${_contents})glsl\"},\n")
endforeach()
file(WRITE ${OUTPUT} "${_text}")
