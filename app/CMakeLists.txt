# The tracelab program, one target per folder, each above the tracer library
# and seeing only the layers it links (cmake/tracelab_layer.cmake):
#
#   cli       the executable: main, the shared render flags, one file per
#    |        command (view, render, compare, bench, inspect)
#    |\______________
#    |       \       \
#  window   bench     |    window: the GLFW window and its event loop
#    |        |       |    bench: the bench's tables and stability scenarios
#  display    |       |    display: what the viewer draws on any GL context
#    |        |       |    (texture, shader pass, ImGui panel); no window
#  viewer     |       |    viewer: what the viewer shows and edits, no GL
#     \_______|_______/
#            io            scenes with warnings, the reference cache, stats JSON
#             |
#          tracer
include(${PROJECT_SOURCE_DIR}/cmake/tracelab_layer.cmake)
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

tracelab_layer(tracelab_io app/io
  io/frame_image_file.cpp
  io/ray_tree_json.cpp
  io/ray_tree_text.cpp
  io/reference_images.cpp
  io/scene_files.cpp
  io/stats_json.cpp
  io/view_file.cpp)
target_link_libraries(tracelab_io PUBLIC tracer)
target_compile_definitions(tracelab_io PRIVATE
  TRACELAB_SOURCE_SCENES="${PROJECT_SOURCE_DIR}/scenes"
  TRACELAB_SHARED_SCENES="${PROJECT_SOURCE_DIR}/../shared/scenes")

tracelab_layer(tracelab_bench app/bench
  bench/accuracy_bench.cpp
  bench/build_bench.cpp
  bench/frame_breakdown_bench.cpp
  bench/growth_bench.cpp
  bench/ladder_bench.cpp
  bench/load_bench.cpp
  bench/ray_kinds_bench.cpp
  bench/recorded_rays.cpp
  bench/scheduler_bench.cpp
  bench/same_tree.cpp
  bench/scene_format_writers.cpp
  bench/stability_bench.cpp
  bench/stability_scenarios.cpp
  bench/timed_frames.cpp)
target_link_libraries(tracelab_bench PUBLIC tracelab_io)

# MPI is optional: without it (or TRACELAB_MPI=OFF) the same commands run
# in one process (single_process_group.cpp in place of mpi_process_group.cpp).
if(TRACELAB_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  set(process_group_source distributed/mpi_process_group.cpp)
  message(STATUS "tracelab: MPI ${MPI_CXX_VERSION}: render and bench --sweep run across ranks")
else()
  set(process_group_source distributed/single_process_group.cpp)
  message(STATUS "tracelab: no MPI (or TRACELAB_MPI=OFF): render and bench --sweep in one process")
endif()
tracelab_layer(tracelab_distributed app/distributed
  distributed/distributed_reference.cpp
  distributed/distributed_render.cpp
  distributed/job_handout.cpp
  distributed/process_group.cpp
  distributed/sweep_file.cpp
  distributed/sweep_results.cpp
  ${process_group_source})
target_link_libraries(tracelab_distributed PUBLIC tracelab_io)
if(MPI_CXX_FOUND)
  target_link_libraries(tracelab_distributed PRIVATE MPI::MPI_CXX)
endif()

tracelab_layer(tracelab_viewer app/viewer
  viewer/accuracy_points.cpp
  viewer/draw_rate.cpp
  viewer/frame_comparison.cpp
  viewer/image_difference.cpp
  viewer/orbit_camera.cpp
  viewer/plot_scale.cpp
  viewer/pixel_inspector.cpp
  viewer/structure_boxes.cpp
  viewer/results_table.cpp
  viewer/view_bookmarks.cpp
  viewer/view_reference.cpp
  viewer/viewer_session.cpp)
target_link_libraries(tracelab_viewer PUBLIC tracelab_io)

# shaders/*.vert|frag become string literals in shader_sources.cpp.
set(TRACELAB_SHADERS
  ${PROJECT_SOURCE_DIR}/shaders/image.vert
  ${PROJECT_SOURCE_DIR}/shaders/image.frag
  ${PROJECT_SOURCE_DIR}/shaders/lines.vert
  ${PROJECT_SOURCE_DIR}/shaders/lines.frag)
set(shader_sources_cpp ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
string(REPLACE ";" "|" shader_list "${TRACELAB_SHADERS}")  # one argument on the command line
add_custom_command(
  OUTPUT ${shader_sources_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${shader_sources_cpp} "-DSHADERS=${shader_list}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/display/embed_shaders.cmake
  DEPENDS ${TRACELAB_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/display/embed_shaders.cmake
  COMMENT "Embedding shaders/ into the viewer"
  VERBATIM)

# Calls GL but links no GL provider, so the GLFW window (libGL) and the
# headless test (OSMesa) both use it.
tracelab_layer(tracelab_display app/display
  display/compare_display.cpp
  display/compare_panel.cpp
  display/elided_text.cpp
  display/frame_texture.cpp
  display/box_overlay.cpp
  display/image_pass.cpp
  display/inspector_panel.cpp
  display/line_pass.cpp
  display/results_panel.cpp
  display/lights_panel.cpp
  display/shader_program.cpp
  display/tone_panel.cpp
  display/toned_frame.cpp
  display/viewer_display.cpp
  display/viewer_panel.cpp
  display/views_panel.cpp
  display/window_capture.cpp
  ${shader_sources_cpp})
target_link_libraries(tracelab_display PUBLIC tracelab_viewer PkgConfig::IMGUI)
# Whoever includes GL headers before gl_api.h still gets the prototypes.
target_compile_definitions(tracelab_display PUBLIC GL_GLEXT_PROTOTYPES)

tracelab_layer(tracelab_window app/window
  window/viewer_window.cpp)
target_link_libraries(tracelab_window PUBLIC tracelab_display PRIVATE glfw OpenGL::GL)

tracelab_layer(tracelab_cli app/cli
  cli/bench_command.cpp
  cli/compare_command.cpp
  cli/depth_range_option.cpp
  cli/inspect_command.cpp
  cli/pixel_option.cpp
  cli/render_command.cpp
  cli/render_options.cpp
  cli/sweep_command.cpp
  cli/tone_options.cpp
  cli/view_command.cpp)
target_link_libraries(tracelab_cli PUBLIC tracelab_bench tracelab_distributed tracelab_window
                      CLI11::CLI11)

add_executable(tracelab cli/main.cpp)
target_link_libraries(tracelab PRIVATE tracelab_cli)
