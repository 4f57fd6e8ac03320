# Writes the GLSL files of shaders/ into one C++ source as raw string
# literals, so the viewer needs no file beside it at run time.
#   cmake -DOUTPUT=out.cpp -DSHADERS="a.vert|b.frag" -P embed_shaders.cmake
set(text "// Generated from shaders/ by app/display/embed_shaders.cmake: do not edit.\n")
string(APPEND text "#include \"app/display/shader_sources.h\"\n\nnamespace tracelab::display {\n")
string(REPLACE "|" ";" SHADERS "${SHADERS}")
foreach(path IN LISTS SHADERS)
  get_filename_component(name "${path}" NAME)
  string(MAKE_C_IDENTIFIER "${name}" identifier)
  file(READ "${path}" source)
  string(APPEND text "const char* const shader_${identifier} = R\"glsl(${source})glsl\";\n")
endforeach()
string(APPEND text "}  // namespace tracelab::display\n")
file(WRITE "${OUTPUT}.tmp" "${text}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
