# tracelab_layer(TARGET FOLDER [sources...]): one folder of the source tree as
# one layer and one library target. The target's include root holds a link to
# its own folder only (build/layers/TARGET/<folder> -> the source folder), so
# a file can include a header of its own layer and of the layers it links,
# and nothing else: a layer that includes one above it does not compile.
# Layers without sources become INTERFACE libraries (header-only).
function(tracelab_layer target folder)
  set(sources ${ARGN})
  set(include_root ${PROJECT_BINARY_DIR}/layers/${target})
  get_filename_component(parent ${include_root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${include_root}/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${include_root}/${folder} SYMBOLIC)
  endif()
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${include_root})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${include_root})
  endif()
endfunction()
