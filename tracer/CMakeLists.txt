# The tracer library, one target per layer. Each layer links only the layers
# below it and sees only their headers (cmake/tracelab_layer.cmake):
#
#   render    settings, stage table, renderer, shader, sampling, lights,
#      |      the viewer's render thread, progressive accumulation
#   accel     the acceleration structures, their builders and leaf tests
#    |   \
#  scene  schedule   scene: triangles, materials, loaders; schedule:
#    |      |        schedulers, the thread pool, the executor
#  geometry |        rays, boxes, camera, triangle tests
#     \     |
#      base          errors, memory          image (beside them): images,
#                                            error metrics, atomic files
#
# No layer links GL, GLFW, ImGui or MPI: the viewer in app/ depends on the
# tracer, never back. `tracer` is all of it, for app/, tests/ and bench/.
include(${PROJECT_SOURCE_DIR}/cmake/tracelab_layer.cmake)

tracelab_layer(tracer_base tracer/base
  base/atomic_file.cpp
  base/file_extension.cpp
  base/read_file.cpp
  base/thread_cpu_time.cpp)

tracelab_layer(tracer_geometry tracer/geometry
  geometry/camera.cpp
  geometry/triangle_box_overlap.cpp)
target_link_libraries(tracer_geometry PUBLIC tracer_base glm::glm)

tracelab_layer(tracer_scene tracer/scene
  scene/automatic_view.cpp
  scene/distinct_triangles.cpp
  scene/generated_sphere.cpp
  scene/gltf_loader.cpp
  scene/obj_loader.cpp
  scene/ply_loader.cpp
  scene/ply_structure.cpp
  scene/polygon_triangulation.cpp
  scene/scene.cpp
  scene/scene_reader.cpp)
target_link_libraries(tracer_scene PUBLIC tracer_geometry
  PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF assimp::assimp)

tracelab_layer(tracer_schedule tracer/schedule
  schedule/executor.cpp
  schedule/queue_scheduler.cpp
  schedule/row_thread_scheduler.cpp
  schedule/sequential_scheduler.cpp
  schedule/thread_pool.cpp
  schedule/tile_scheduler.cpp)
target_link_libraries(tracer_schedule PUBLIC tracer_base Threads::Threads)

tracelab_layer(tracer_accel tracer/accel
  accel/binned_sah_builder.cpp
  accel/flat_triangles.cpp
  accel/leaf_triangles.cpp
  accel/nested_shapes.cpp
  accel/octree_bvh.cpp
  accel/sah_bvh.cpp
  accel/tree_boxes.cpp
  accel/wide_bvh.cpp
  accel/wide_bvh_collapse.cpp)
target_link_libraries(tracer_accel PUBLIC tracer_scene tracer_schedule)

tracelab_layer(tracer_image tracer/image
  image/display_encoding.cpp
  image/exr_image.cpp
  image/float_image.cpp
  image/image.cpp
  image/image_error.cpp
  image/image_format.cpp
  image/tone_mapping.cpp)
target_link_libraries(tracer_image PUBLIC tracer_base PRIVATE PkgConfig::STB OpenEXR::OpenEXR)

tracelab_layer(tracer_render tracer/render
  render/area_lights.cpp
  render/background_renderer.cpp
  render/progressive_accumulator.cpp
  render/pixel_inspection.cpp
  render/ray_tree.cpp
  render/ray_tree_retrace.cpp
  render/render_settings.cpp
  render/renderer.cpp
  render/shading_lanes.cpp
  render/stage_table.cpp
  render/whitted_shader.cpp)
target_link_libraries(tracer_render PUBLIC tracer_accel tracer_image)

add_library(tracer INTERFACE)
target_link_libraries(tracer INTERFACE tracer_render)

# Optional third-party references, each behind a compile definition so the
# build works without them: oneTBB (the `tbb` scheduler) and Embree 3 (the
# `embree` structure). The stage table has their rows only when found.
if(TRACELAB_TBB)
  find_package(TBB CONFIG QUIET)
endif()
if(TBB_FOUND)
  target_sources(tracer_schedule PRIVATE schedule/tbb_scheduler.cpp)
  target_link_libraries(tracer_schedule PRIVATE TBB::tbb)
  target_compile_definitions(tracer_schedule PUBLIC TRACELAB_HAS_TBB=1)
  message(STATUS "tracelab: oneTBB ${TBB_VERSION}: the tbb scheduler is built")
else()
  message(STATUS "tracelab: no oneTBB (libtbb-dev): no tbb scheduler")
endif()

if(TRACELAB_EMBREE)
  find_package(embree 3 CONFIG QUIET)
endif()
if(embree_FOUND)
  target_sources(tracer_accel PRIVATE accel/embree_scene.cpp)
  target_link_libraries(tracer_accel PRIVATE embree)
  target_compile_definitions(tracer_accel PUBLIC TRACELAB_HAS_EMBREE=1)
  set(TRACELAB_WITH_EMBREE ON PARENT_SCOPE)  # tests/ adds the agreement test
  message(STATUS "tracelab: Embree ${embree_VERSION}: the embree structure is built")
else()
  message(STATUS "tracelab: no Embree 3 (libembree-dev): no embree structure")
endif()
