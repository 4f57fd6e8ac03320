# The GoogleTest suite, as three programs so CI can run each where it belongs:
#   tracelab_tests         everything on one thread's worth of logic (geometry,
#                          loader, settings, every stage against the reference,
#                          the inspector's ray tree)
#   tracelab_thread_tests  thread pool, schedulers, the viewer's render thread
#                          and the parallel octree and SAH builds only: the one
#                          CI runs under ThreadSanitizer
#   tracelab_app_tests     the app's layers that need no GL (viewer session,
#                          chart points, A/B difference, stability scenarios)
#   tracelab_cli_tests     runs the real `tracelab` executable (when it is built)
# Each test shows up in ctest on its own through gtest_discover_tests.
include(GoogleTest)

# Helpers every program shares: where the scenes are, loading, temp files, rendering.
include(${PROJECT_SOURCE_DIR}/cmake/tracelab_layer.cmake)
tracelab_layer(tracelab_test_scenes tests test_scenes.cpp)
target_link_libraries(tracelab_test_scenes PUBLIC tracer GTest::gtest)
target_compile_definitions(tracelab_test_scenes PUBLIC
  TRACELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  # Optional: the larger scenes next to the repository (skipped when absent).
  TRACELAB_SHARED_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/scenes")

add_executable(tracelab_tests
  aabb_test.cpp
  atomic_file_test.cpp
  automatic_view_test.cpp
  box_lanes_test.cpp
  camera_packet_test.cpp
  display_encoding_test.cpp
  distinct_triangles_test.cpp
  exr_image_test.cpp
  gltf_loader_test.cpp
  hostile_rays_test.cpp
  image_error_test.cpp
  inspect_test.cpp
  leaf_test_test.cpp
  obj_line_forms_test.cpp
  obj_loader_test.cpp
  octree_test.cpp
  ply_loader_test.cpp
  progressive_accumulator_test.cpp
  render_region_test.cpp
  sah_bvh_test.cpp
  sampling_test.cpp
  scene_formats_test.cpp
  settings_test.cpp
  shading_lanes_test.cpp
  stage_parity_test.cpp
  triangle_box_overlap_test.cpp
  triangle_intersect8_test.cpp
  tone_mapping_test.cpp
  tree_boxes_test.cpp
  triangle_test.cpp
  wide_bvh_test.cpp
)
if(TRACELAB_WITH_EMBREE)
  target_sources(tracelab_tests PRIVATE embree_scene_test.cpp)
endif()
target_link_libraries(tracelab_tests PRIVATE tracelab_test_scenes GTest::gtest_main)
gtest_discover_tests(tracelab_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/assimp_lsan.supp")  # Assimp's own leak

add_executable(tracelab_thread_tests
  background_renderer_test.cpp
  executor_test.cpp
  frame_cpu_time_test.cpp
  parallel_build_test.cpp
  scheduler_test.cpp
  thread_pool_test.cpp
)
target_link_libraries(tracelab_thread_tests PRIVATE tracelab_test_scenes GTest::gtest_main)
if(TARGET tracelab_bench)
  target_sources(tracelab_thread_tests PRIVATE stability_parallel_build_test.cpp)
  target_link_libraries(tracelab_thread_tests PRIVATE tracelab_bench)
endif()
gtest_discover_tests(tracelab_thread_tests DISCOVERY_TIMEOUT 60)

# The layers: no file includes a layer above or beside its own, and the
# tracer includes no GL, window, ImGui or MPI header.
find_package(Python3 COMPONENTS Interpreter)
# scene_formats_test runs scripts/write_scene_formats.py with it.
set_source_files_properties(scene_formats_test.cpp PROPERTIES COMPILE_DEFINITIONS
  "TRACELAB_PYTHON=\"${Python3_EXECUTABLE}\";TRACELAB_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
if(Python3_FOUND)
  add_test(NAME Layers.IncludeOnlyTheirOwnAndLowerLayers
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py)
endif()

# The app's layers that need no GL: the viewer's session and chart points,
# the bench's stability scenarios.
if(TARGET tracelab_viewer)
  add_executable(tracelab_app_tests
    frame_comparison_test.cpp
    image_difference_test.cpp
    pixel_inspector_test.cpp
    accuracy_bench_test.cpp
    frame_breakdown_bench_test.cpp
    results_table_test.cpp
    stability_test.cpp
    sweep_results_test.cpp
    viewer_lights_test.cpp
    viewer_session_test.cpp)
  target_link_libraries(tracelab_app_tests PRIVATE
    tracelab_viewer tracelab_bench tracelab_distributed tracelab_test_scenes GTest::gtest_main)
  gtest_discover_tests(tracelab_app_tests DISCOVERY_TIMEOUT 60)
endif()

if(TARGET tracelab)
  add_executable(tracelab_cli_tests cli_test.cpp render_options_test.cpp)
  target_link_libraries(tracelab_cli_tests PRIVATE tracelab_cli tracelab_test_scenes GTest::gtest_main)
  target_compile_definitions(tracelab_cli_tests PRIVATE TRACELAB_EXE="$<TARGET_FILE:tracelab>")
  add_dependencies(tracelab_cli_tests tracelab)
  gtest_discover_tests(tracelab_cli_tests DISCOVERY_TIMEOUT 60)

  # render and bench --sweep across MPI ranks: mpirun -np 1..3 on the program
  # (distributed/mpi_cases.sh), skipped when it is built without MPI.
  foreach(case render_parity reference_parity sweep_rerun sweep_killed_rank render_killed_rank)
    add_test(NAME Distributed.${case}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/distributed/mpi_cases.sh ${case}
              $<TARGET_FILE:tracelab> ${PROJECT_SOURCE_DIR}/scenes)
    set_tests_properties(Distributed.${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endif()

# The viewer's display path on OSMesa, headless: the project's shaders and
# panel on a real GL 4.5 core context (llvmpipe), read back and checked. Its
# own program because it links OSMesa as the GL provider (never with libGL).
# ImGui's OpenGL3 backend in Debian's libimgui.a opens libGL itself, so this
# program compiles the backend source Debian ships among libimgui-dev's
# examples, with the GL prototypes OSMesa exports; nothing is copied here.
if(TARGET tracelab_display)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  find_file(IMGUI_OPENGL3_BACKEND_SOURCE imgui_impl_opengl3.cpp
    PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH)
  if(OSMESA_FOUND AND IMGUI_OPENGL3_BACKEND_SOURCE)
    add_executable(tracelab_osmesa_tests
      osmesa_display_test.cpp
      ${IMGUI_OPENGL3_BACKEND_SOURCE})
    set_source_files_properties(${IMGUI_OPENGL3_BACKEND_SOURCE} PROPERTIES
      COMPILE_DEFINITIONS "IMGUI_IMPL_OPENGL_LOADER_CUSTOM;GL_GLEXT_PROTOTYPES"
      COMPILE_OPTIONS "-include;GL/gl.h;-w")  # Debian's source, built as shipped
    target_include_directories(tracelab_osmesa_tests PRIVATE /usr/include/imgui/backends)
    target_link_libraries(tracelab_osmesa_tests PRIVATE
      tracelab_display tracelab_test_scenes PkgConfig::OSMESA GTest::gtest_main)
    gtest_discover_tests(tracelab_osmesa_tests TEST_PREFIX "osmesa." DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT
        "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/osmesa_lsan.supp")
  else()
    message(STATUS "tracelab: no OSMesa or no imgui_impl_opengl3.cpp: the headless display test is not built")
  endif()
endif()
