# Writes every shaders/*.vert|frag file into one C++ header as raw string constants
# (slice.frag -> kShader_slice_frag). Run with -DSHADER_DIR=... -DOUT=...
file(GLOB _shaders ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag)
list(SORT _shaders)
set(_text "// Generated from shaders/ by ui/embed_shaders.cmake: do not edit.\n#pragma once\n\nnamespace vs::ui {\n")
foreach(_file IN LISTS _shaders)
  get_filename_component(_name ${_file} NAME)
  string(REPLACE "." "_" _id ${_name})
  file(READ ${_file} _source)
  string(APPEND _text "inline constexpr const char* kShader_${_id} = R\"glsl(${_source})glsl\";\n")
endforeach()
string(APPEND _text "}  // namespace vs::ui\n")
file(WRITE ${OUT}.tmp "${_text}")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
