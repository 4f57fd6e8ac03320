#include "tracer/scene/ply_loader.h"

#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include "tracer/base/error.h"
#include "tracer/base/read_file.h"
#include "tracer/scene/polygon_triangulation.h"
#include "tracer/scene/scene_limits.h"

namespace tracer {
namespace {

// A PLY header is text lines; a longer one is no mesh header.
constexpr size_t kMaxPlyHeaderBytes = size_t(1) << 20;

std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

size_t ply_type_bytes(std::string_view type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

// The header, checked before Assimp reads the file: each element's count
// times the fewest bytes one element can take (binary: its fixed part; ASCII:
// one character per property) must fit in what follows the header, so a
// header claiming 2^40 vertices is refused by name instead of allocated.
void check_ply_header(const std::string& bytes, const std::string& path) {
  const auto fail = [&](size_t line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
  };
  if (bytes.compare(0, 3, "ply") != 0 || bytes.size() < 4 || (bytes[3] != '\n' && bytes[3] != '\r'))
    throw InputError(path + ": not a PLY file (it does not start with 'ply')");
  // The header ends at a line that is "end_header" and nothing else (a
  // comment may contain the word; Assimp then searched past the file).
  size_t body = std::string::npos;
  for (size_t at = 0; at < bytes.size() && at < kMaxPlyHeaderBytes;) {
    size_t next = bytes.find('\n', at);
    if (next == std::string::npos) next = bytes.size();
    std::string_view line(bytes.data() + at, next - at);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
    if (line == "end_header") {
      body = std::min(next + 1, bytes.size());
      break;
    }
    at = next + 1;
  }
  if (body == std::string::npos)
    throw InputError(path + ": no 'end_header' line in the first " +
                     std::to_string(kMaxPlyHeaderBytes) + " bytes: not a PLY header");
  const uint64_t body_bytes = bytes.size() - body;
  std::istringstream lines(bytes.substr(0, body));
  bool ascii = false, have_format = false, faces_seen = false;
  struct Element {
    std::string name;
    uint64_t count = 0;
    uint64_t min_bytes = 0;
    size_t line = 0;
    bool x = false, y = false, z = false;
  };
  std::vector<Element> elements;
  size_t number = 0;
  for (std::string text; std::getline(lines, text);) {
    ++number;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream words(text);
    std::string key;
    words >> key;
    if (key.empty() || key == "ply" || key == "comment" || key == "obj_info") continue;
    if (key != "format" && key != "element" && key != "property" && key != "end_header")
      fail(number, "'" + key + "' is no PLY header keyword");
    if (key == "format") {
      std::string format;
      words >> format;
      if (format == "ascii") {
        ascii = true;
      } else if (format != "binary_little_endian" && format != "binary_big_endian") {
        fail(number, "unknown PLY format '" + format + "'");
      }
      have_format = true;
    } else if (key == "element") {
      Element element;
      std::string count;
      words >> element.name >> count;
      if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos ||
          count.size() > 19)
        fail(number,
             "element '" + element.name + "' has no count a PLY can hold ('" + count + "')");
      element.count = std::stoull(count);
      element.line = number;
      if (element.name == "face") faces_seen = true;
      if (element.name == "vertex" && faces_seen)
        fail(number, "vertices are declared after faces (Assimp reads them first)");
      elements.push_back(element);
    } else if (key == "end_header") {
      break;
    } else if (key == "property") {
      if (elements.empty()) fail(number, "a property before any element");
      Element& element = elements.back();
      std::string type;
      words >> type;
      size_t bytes_each = 0;
      std::string name;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> name;
        bytes_each = ply_type_bytes(count_type);
        if (bytes_each == 0 || ply_type_bytes(item_type) == 0)
          fail(number, "unknown list type '" + count_type + " " + item_type + "'");
      } else {
        words >> name;
        bytes_each = ply_type_bytes(type);
        if (bytes_each == 0) fail(number, "unknown property type '" + type + "'");
      }
      element.min_bytes += ascii ? 1 : bytes_each;
      element.x = element.x || name == "x";
      element.y = element.y || name == "y";
      element.z = element.z || name == "z";
    }
  }
  if (!have_format) throw InputError(path + ": a PLY header needs a 'format' line");
  uint64_t need = 0;
  for (const Element& element : elements) {
    if (element.name == "vertex" && !(element.x && element.y && element.z))
      fail(element.line, "the vertices have no x, y and z");
    if (element.name == "vertex" && element.count > kMaxSceneVertices)
      fail(element.line, std::to_string(element.count) + " vertices; tracelab holds at most " +
                             std::to_string(kMaxSceneVertices));
    if (element.name == "face" && element.count > kMaxSceneTriangles)
      fail(element.line, std::to_string(element.count) + " faces; tracelab holds at most " +
                             std::to_string(kMaxSceneTriangles));
    // An element of no properties takes no bytes: count it as one, so its
    // count is bounded too.
    const uint64_t each = std::max<uint64_t>(element.min_bytes, 1);
    if (element.count > body_bytes / each || element.count * each > body_bytes - need)
      fail(element.line, "the header claims " + std::to_string(element.count) + " " + element.name +
                             " elements, more than the " + std::to_string(body_bytes) +
                             " bytes after it can hold");
    need += element.count * each;
  }
}

}  // namespace

Scene load_ply(const std::string& path, const WarningSink& warn) {
  return parse_ply(read_regular_file(path, "scene", kMaxSceneFileBytes), path, warn);
}

Scene parse_ply(const std::string& bytes, const std::string& path, const WarningSink& warn) {
  check_ply_header(bytes, path);
  // No post-processing flag: Assimp's steps would weld, reorder or split.
  Assimp::Importer importer;
  const aiScene* file = importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, "ply");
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
