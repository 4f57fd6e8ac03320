# The tracelab program: thin commands over the tracer library, and the viewer.
#   tracelab_commands  render, bench and the shared flags (no GL)
#   tracelab_display   what the viewer draws: texture upload, the shaders/
#                      pass, the ImGui panel, and the session they show. It
#                      calls GL but links no GL provider, so the GLFW app
#                      (libGL) and the headless test (OSMesa) both use it.
#   tracelab           the executable: GLFW window + the commands
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(tracelab_commands STATIC
  accuracy_bench.cpp
  bench_command.cpp
  cli_options.cpp
  compare_command.cpp
  growth_bench.cpp
  ray_kinds_bench.cpp
  reference_images.cpp
  render_command.cpp
  same_tree.cpp
  scene_files.cpp
  stability_bench.cpp
  stats_json.cpp
)
target_link_libraries(tracelab_commands PUBLIC tracer CLI11::CLI11)
target_compile_definitions(tracelab_commands PRIVATE
  TRACELAB_SOURCE_SCENES="${PROJECT_SOURCE_DIR}/scenes"
  TRACELAB_SHARED_SCENES="${PROJECT_SOURCE_DIR}/../shared/scenes")

# shaders/*.vert|frag become string literals in shader_sources.cpp.
set(TRACELAB_SHADERS
  ${PROJECT_SOURCE_DIR}/shaders/image.vert
  ${PROJECT_SOURCE_DIR}/shaders/image.frag)
set(shader_sources_cpp ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
string(REPLACE ";" "|" shader_list "${TRACELAB_SHADERS}")  # one argument on the command line
add_custom_command(
  OUTPUT ${shader_sources_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${shader_sources_cpp} "-DSHADERS=${shader_list}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/display/embed_shaders.cmake
  DEPENDS ${TRACELAB_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/display/embed_shaders.cmake
  COMMENT "Embedding shaders/ into the viewer"
  VERBATIM)

add_library(tracelab_display STATIC
  display/frame_texture.cpp
  display/image_pass.cpp
  display/shader_program.cpp
  display/viewer_display.cpp
  display/viewer_panel.cpp
  display/window_capture.cpp
  orbit_camera.cpp
  viewer_session.cpp
  view_reference.cpp
  accuracy_points.cpp
  ${shader_sources_cpp}
)
target_link_libraries(tracelab_display PUBLIC tracer tracelab_commands PkgConfig::IMGUI)
# Whoever includes GL headers before gl_api.h still gets the prototypes.
target_compile_definitions(tracelab_display PUBLIC GL_GLEXT_PROTOTYPES)

add_executable(tracelab
  main.cpp
  view_command.cpp
  viewer_window.cpp
)
target_link_libraries(tracelab PRIVATE tracelab_commands tracelab_display glfw OpenGL::GL)
