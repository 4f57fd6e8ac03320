#include "tracer/scene/ply_loader.h"

#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <vector>

#include "tracer/base/error.h"
#include "tracer/base/number_text.h"
#include "tracer/base/read_file.h"
#include "tracer/scene/ply_structure.h"
#include "tracer/scene/polygon_triangulation.h"
#include "tracer/scene/scene_limits.h"

namespace tracer {

Scene load_ply(const std::string& path, const WarningSink& warn) {
  return parse_ply(read_regular_file(path, "scene", kMaxSceneFileBytes), path, warn);
}

Scene parse_ply(const std::string& bytes, const std::string& path, const WarningSink& warn) {
  const std::string screened = screened_ply(bytes, path, warn);
  // No post-processing flag: Assimp's steps would weld, reorder or split.
  Assimp::Importer importer;
  const aiScene* file = importer.ReadFileFromMemory(screened.data(), screened.size(), 0, "ply");
  if (!file) throw InputError(path + ": unreadable PLY (" + importer.GetErrorString() + ")");
  if (file->mNumMeshes > 1)
    warn(path + ": Assimp split the faces into " + std::to_string(file->mNumMeshes) +
         " meshes (per-face materials); triangle ids follow its meshes, not the file");

  Scene scene;
  scene.source = path;
  std::map<std::array<float, 3>, uint32_t> colour_material;  // vertex colours -> material
  for (unsigned m = 0; m < file->mNumMeshes; ++m) {
    const aiMesh& mesh = *file->mMeshes[m];
    const uint32_t base = uint32_t(scene.positions.size());
    if (mesh.mNumVertices > kMaxSceneVertices - scene.positions.size())
      throw InputError(path + ": more than " + std::to_string(kMaxSceneVertices) + " vertices");
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      for (const float c : {p.x, p.y, p.z})
        if (!std::isfinite(c) || std::fabs(c) > kMaxCoordinate)
          throw InputError(
              path + ": vertex " + std::to_string(v) + " has coordinate " + number_text(c) +
              (std::isfinite(c) ? ", beyond +-1e12, past which float ray arithmetic overflows"
                                : ", NaN or infinite"));
      scene.positions.emplace_back(p.x, p.y, p.z);
    }
    // A vertex normal of zero length (or a file without them) leaves its
    // triangles flat, as an OBJ face without vn.
    std::vector<bool> has_normal(mesh.mNumVertices, false);
    if (mesh.HasNormals()) {
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D& n = mesh.mNormals[v];
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z))
          throw InputError(path + ": vertex " + std::to_string(v) +
                           " has a NaN or infinite normal");
        has_normal[v] = n.x != 0.0f || n.y != 0.0f || n.z != 0.0f;
      }
    }
    const uint32_t normal_base = uint32_t(scene.normals.size());
    if (mesh.HasNormals())
      for (unsigned v = 0; v < mesh.mNumVertices; ++v)
        scene.normals.emplace_back(mesh.mNormals[v].x, mesh.mNormals[v].y, mesh.mNormals[v].z);
    const bool colours = mesh.HasVertexColors(0);

    std::vector<glm::vec3> corners;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices < 3)
        throw InputError(path + ": face " + std::to_string(f) + " has " +
                         std::to_string(face.mNumIndices) + " corners; a face needs at least 3");
      corners.resize(face.mNumIndices);
      for (unsigned c = 0; c < face.mNumIndices; ++c) {
        if (face.mIndices[c] >= mesh.mNumVertices)
          throw InputError(path + ": face " + std::to_string(f) + ": vertex index " +
                           std::to_string(face.mIndices[c]) + " is out of range (" +
                           std::to_string(mesh.mNumVertices) + " vertices)");
        corners[c] = scene.positions[base + face.mIndices[c]];
      }
      const auto triangles = triangulate_polygon(corners);
      if (!triangles)
        throw InputError(path + ": face " + std::to_string(f) + ": a concave face of " +
                         std::to_string(corners.size()) +
                         " vertices; tracelab splits concave faces of at most " +
                         std::to_string(kMaxEarClippedCorners));
      if (triangles->size() > kMaxSceneTriangles - scene.triangles.size())
        throw InputError(path + ": more than " + std::to_string(kMaxSceneTriangles) + " triangles");
      for (const std::array<size_t, 3>& t : *triangles) {
        TriangleIndices tri{};
        bool smooth = true;
        glm::vec3 colour(0.0f);
        for (int c = 0; c < 3; ++c) {
          const unsigned index = face.mIndices[t[size_t(c)]];
          tri.vertex[c] = base + index;
          tri.normal[c] = normal_base + index;
          smooth = smooth && has_normal[index];
          if (colours) {
            const aiColor4D& rgba = mesh.mColors[0][index];
            colour += glm::vec3(rgba.r, rgba.g, rgba.b) / 3.0f;
          }
        }
        if (!smooth) tri.normal[0] = tri.normal[1] = tri.normal[2] = kNoNormal;
        uint32_t material = 0;
        if (colours) {
          for (int c = 0; c < 3; ++c)
            colour[c] = std::isnan(colour[c]) ? 0.0f : std::clamp(colour[c], 0.0f, 1.0f);
          const auto [it, added] = colour_material.emplace(
              std::array<float, 3>{colour.x, colour.y, colour.z}, uint32_t(scene.materials.size()));
          if (added) {
            Material coloured = default_material();
            coloured.name = "vertex colour";
            coloured.diffuse = colour;
            scene.materials.push_back(coloured);
          }
          material = it->second;
        } else if (scene.materials.empty()) {
          scene.materials.push_back(default_material());
        }
        // A new shape whenever the material changes, as OBJ's groups.
        if (scene.shapes.empty() || scene.shapes.back().material != material)
          scene.shapes.push_back(Shape{"ply", material, {}});
        tri.material = material;
        tri.shape = uint32_t(scene.shapes.size() - 1);
        scene.shapes.back().triangles.push_back(uint32_t(scene.triangles.size()));
        scene.triangles.push_back(tri);
      }
    }
  }
  if (scene.triangles.empty()) throw InputError("no triangles in " + path);
  check_scene_extent(scene);
  if (scene.materials.empty()) scene.materials.push_back(default_material());
  scene.validate();
  return scene;
}

}  // namespace tracer
