# The GoogleTest suite, as three programs so CI can run each where it belongs:
#   tracelab_tests         everything on one thread's worth of logic (geometry,
#                          loader, settings, every stage against the reference)
#   tracelab_thread_tests  thread pool, schedulers and the parallel octree and
#                          SAH builds only: the one CI runs under ThreadSanitizer
#   tracelab_cli_tests     runs the real `tracelab` executable (when it is built)
# Each test shows up in ctest on its own through gtest_discover_tests.
include(GoogleTest)

# Helpers every program shares: where the scenes are, loading, temp files, rendering.
add_library(tracelab_test_scenes STATIC test_scenes.cpp)
target_link_libraries(tracelab_test_scenes PUBLIC tracer GTest::gtest)
target_compile_definitions(tracelab_test_scenes PUBLIC
  TRACELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  # Optional: the larger scenes next to the repository (skipped when absent).
  TRACELAB_SHARED_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/scenes")

add_executable(tracelab_tests
  aabb_test.cpp
  obj_loader_test.cpp
  octree_test.cpp
  sah_bvh_test.cpp
  settings_test.cpp
  stage_parity_test.cpp
  triangle_box_overlap_test.cpp
  triangle_intersect8_test.cpp
  triangle_test.cpp
)
target_link_libraries(tracelab_tests PRIVATE tracelab_test_scenes GTest::gtest_main)
gtest_discover_tests(tracelab_tests DISCOVERY_TIMEOUT 60)

add_executable(tracelab_thread_tests
  parallel_build_test.cpp
  scheduler_test.cpp
  thread_pool_test.cpp
)
target_link_libraries(tracelab_thread_tests PRIVATE tracelab_test_scenes GTest::gtest_main)
gtest_discover_tests(tracelab_thread_tests DISCOVERY_TIMEOUT 60)

if(TARGET tracelab)
  add_executable(tracelab_cli_tests cli_test.cpp)
  target_link_libraries(tracelab_cli_tests PRIVATE tracelab_test_scenes GTest::gtest_main)
  target_compile_definitions(tracelab_cli_tests PRIVATE TRACELAB_EXE="$<TARGET_FILE:tracelab>")
  add_dependencies(tracelab_cli_tests tracelab)
  gtest_discover_tests(tracelab_cli_tests DISCOVERY_TIMEOUT 60)
endif()
