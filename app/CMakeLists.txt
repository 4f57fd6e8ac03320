# The tracelab program: thin commands over the tracer library.
add_executable(tracelab
  bench_command.cpp
  cli_options.cpp
  main.cpp
  render_command.cpp
  scene_files.cpp
  stats_json.cpp
)
target_link_libraries(tracelab PRIVATE tracer CLI11::CLI11)
target_compile_definitions(tracelab PRIVATE
  TRACELAB_SOURCE_SCENES="${PROJECT_SOURCE_DIR}/scenes")
