#include "tracer/scene/scene_reader.h"

#include "tracer/base/error.h"
#include "tracer/base/file_extension.h"
#include "tracer/base/read_file.h"
#include "tracer/scene/gltf_loader.h"
#include "tracer/scene/obj_loader.h"
#include "tracer/scene/ply_loader.h"

namespace tracer {

Scene load_scene_file(const std::string& path, const WarningSink& warn) {
  const std::string extension = lowercase_extension(path);
  if (extension == ".obj") return load_obj(path, warn);
  if (extension == ".gltf" || extension == ".glb") return load_gltf(path, warn);
  if (extension == ".ply") return load_ply(path, warn);
  // A directory, FIFO or missing path is named as such, whatever its name.
  if (!is_regular_file(path)) read_regular_file(path, "scene", kMaxSceneFileBytes);
  throw InputError(path + ": unknown scene format" +
                   (extension.empty() ? std::string(" (no extension)") : " '" + extension + "'") +
                   "; tracelab reads " + std::string(kSceneFormats));
}

}  // namespace tracer
