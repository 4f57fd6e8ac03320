# Google Benchmark microbenchmarks of the tracer's hot paths: one file per thing
# measured, one shared main (benchmark::benchmark_main). Like tests/, it links
# tracer only. Each file registers its benchmarks from a static initializer,
# and GCC runs those in link order, so the sources are listed in the order the
# table should read: primitives first, then traversal, then the build.
add_executable(tracelab_microbench
  benchmark_scenes.cpp
  triangle_benchmark.cpp
  box_benchmark.cpp
  triangle_box_overlap_benchmark.cpp
  traversal_benchmark.cpp
  octree_build_benchmark.cpp
  sah_build_benchmark.cpp
  cancel_latency_benchmark.cpp
)
include(${PROJECT_SOURCE_DIR}/cmake/tracelab_layer.cmake)
tracelab_layer(tracelab_microbench_headers bench)
target_link_libraries(tracelab_microbench PRIVATE tracelab_microbench_headers
  tracer benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(tracelab_microbench PRIVATE
  TRACELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  # Larger scenes shared between checkouts; absent on some machines, so the
  # benchmarks that need them skip with a message instead of failing.
  TRACELAB_SHARED_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/scenes")
