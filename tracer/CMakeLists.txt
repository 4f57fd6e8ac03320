# The tracer library: geometry, acceleration structures, schedulers, shading.
# It links no GL, GLFW or ImGui: the viewer in app/ depends on it, never back.
add_library(tracer STATIC
  area_lights.cpp
  background_renderer.cpp
  binned_sah_builder.cpp
  camera.cpp
  flat_triangles.cpp
  generated_sphere.cpp
  float_image.cpp
  image.cpp
  image_error.cpp
  leaf_triangles.cpp
  nested_shapes.cpp
  obj_loader.cpp
  octree_bvh.cpp
  progressive_accumulator.cpp
  queue_scheduler.cpp
  render_settings.cpp
  renderer.cpp
  row_thread_scheduler.cpp
  sah_bvh.cpp
  scene.cpp
  sequential_scheduler.cpp
  stability_scenarios.cpp
  stage_table.cpp
  thread_pool.cpp
  tile_scheduler.cpp
  triangle_box_overlap.cpp
  whitted_shader.cpp
  wide_bvh.cpp
  wide_bvh_collapse.cpp
)
target_include_directories(tracer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tracer PUBLIC glm::glm Threads::Threads
  PRIVATE tinyobjloader::tinyobjloader PkgConfig::STB)

# Optional third-party references, each behind a compile definition so the
# build works without them: oneTBB (the `tbb` scheduler) and Embree 3 (the
# `embree` structure). The stage table has their rows only when found.
if(TRACELAB_TBB)
  find_package(TBB CONFIG QUIET)
endif()
if(TBB_FOUND)
  target_sources(tracer PRIVATE tbb_scheduler.cpp)
  target_link_libraries(tracer PRIVATE TBB::tbb)
  target_compile_definitions(tracer PUBLIC TRACELAB_HAS_TBB=1)
  message(STATUS "tracelab: oneTBB ${TBB_VERSION}: the tbb scheduler is built")
else()
  message(STATUS "tracelab: no oneTBB (libtbb-dev): no tbb scheduler")
endif()

if(TRACELAB_EMBREE)
  find_package(embree 3 CONFIG QUIET)
endif()
if(embree_FOUND)
  target_sources(tracer PRIVATE embree_scene.cpp)
  target_link_libraries(tracer PRIVATE embree)
  target_compile_definitions(tracer PUBLIC TRACELAB_HAS_EMBREE=1)
  set(TRACELAB_WITH_EMBREE ON PARENT_SCOPE)  # tests/ adds the agreement test
  message(STATUS "tracelab: Embree ${embree_VERSION}: the embree structure is built")
else()
  message(STATUS "tracelab: no Embree 3 (libembree-dev): no embree structure")
endif()
