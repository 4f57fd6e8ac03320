#include "tracer/scene/gltf_loader.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <map>
#include <set>
#include <sstream>

#include "tracer/base/error.h"
#include "tracer/base/number_text.h"
#include "tracer/base/read_file.h"
#include "tracer/scene/scene_limits.h"

namespace tracer {
namespace {

constexpr int kTriangles = 4, kTriangleStrip = 5, kTriangleFan = 6;  // glTF primitive modes

// The extensions this reader understands; any other is named in one warning.
const std::set<std::string> kReadExtensions = {
    "KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_specular",
    "KHR_materials_emissive_strength", "KHR_lights_punctual"};

// One warning per ignored feature, however many primitives use it.
class FeatureWarnings {
 public:
  FeatureWarnings(const std::string& path, const WarningSink& warn) : path_(path), warn_(warn) {}
  void operator()(const std::string& feature, const std::string& text) {
    if (warned_.insert(feature).second) warn_(path_ + ": " + text);
  }

 private:
  const std::string& path_;
  const WarningSink& warn_;
  std::set<std::string> warned_;
};

// What tinygltf may read besides the file: external buffers (and image
// files, never decoded), each a regular file within the scene size limit,
// and all of them together too.
struct BufferFiles {
  size_t total_bytes = 0;
};

bool read_buffer_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                      void* user) {
  auto& files = *static_cast<BufferFiles*>(user);
  try {
    const std::string bytes = read_regular_file(path, "glTF buffer", kMaxSceneFileBytes);
    if (bytes.size() > kMaxSceneFileBytes - files.total_bytes)
      throw InputError(path + ": the glTF's buffers exceed " + std::to_string(kMaxSceneFileBytes) +
                       " bytes together");
    files.total_bytes += bytes.size();
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const InputError& e) {
    if (err) *err += std::string(e.what()) + "\n";
    return false;
  }
}
// Anything that exists, so read_buffer_file names a directory or device as such.
bool buffer_file_exists(const std::string& path, void*) {
  std::error_code error;
  return std::filesystem::exists(path, error);
}
std::string keep_path(const std::string& path, void*) { return path; }
bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "tracelab writes no glTF";
  return false;
}
// Images are kept undecoded: tracelab reads no texture, and a hostile PNG
// is then never decompressed.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

// The GLB container, checked before tinygltf reads it, so a header that
// claims more than the file holds (a 4 GB chunk) is refused by name.
void check_glb_header(const std::string& bytes, const std::string& path) {
  const auto u32 = [&](size_t at) {
    uint32_t value = 0;
    std::memcpy(&value, bytes.data() + at, 4);
    return value;  // GLB is little-endian, as this machine
  };
  if (bytes.size() < 20) throw InputError(path + ": a GLB file needs a 20-byte header");
  if (u32(4) != 2)
    throw InputError(path + ": GLB version " + std::to_string(u32(4)) + "; tracelab reads 2");
  if (u32(8) != bytes.size())
    throw InputError(path + ": the GLB header says " + std::to_string(u32(8)) +
                     " bytes, the file has " + std::to_string(bytes.size()));
  size_t at = 12;
  for (int chunk = 0; at < bytes.size(); ++chunk) {
    if (bytes.size() - at < 8)
      throw InputError(path + ": GLB chunk " + std::to_string(chunk) + " has a truncated header");
    const uint64_t length = u32(at);
    if (length > bytes.size() - at - 8)
      throw InputError(path + ": GLB chunk " + std::to_string(chunk) + " claims " +
                       std::to_string(length) + " bytes; the file has " +
                       std::to_string(bytes.size() - at - 8) + " after its header");
    at += 8 + size_t(length);
  }
}

// A typed view of an accessor's elements, checked to lie within its buffer.
struct AccessorData {
  const unsigned char* first = nullptr;
  size_t count = 0;
  size_t stride = 0;
  int component_type = 0;
};

size_t component_bytes(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

class GltfReader {
 public:
  GltfReader(const tinygltf::Model& model, const std::string& path, const WarningSink& warn)
      : model_(model), path_(path), warn_(warn), features_(path, warn) {}

  Scene read();

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_ + ": " + what); }
  AccessorData accessor(int index, int type, const std::string& what) const;
  uint32_t vertices(int accessor_index, const glm::dmat4& world, bool identity,
                    const std::string& what);
  uint32_t normals(int accessor_index, const glm::dmat3& normal_matrix, bool identity,
                   const std::string& what);
  std::vector<uint32_t> indices(const tinygltf::Primitive& primitive, size_t vertex_count,
                                const std::string& what) const;
  uint32_t material(int index);
  Material convert_material(const tinygltf::Material& m);
  void add_mesh(int mesh_index, const glm::dmat4& world);
  void place_camera(int camera_index, const glm::dmat4& world);
  void place_light(const tinygltf::Node& node, const glm::dmat4& world);
  void warn_ignored_features();

  const tinygltf::Model& model_;
  const std::string& path_;
  const WarningSink& warn_;
  FeatureWarnings features_;
  Scene scene_;
  std::map<int, uint32_t> materials_;                  // glTF material (-1: none) -> ours
  std::map<int, uint32_t> vertex_base_, normal_base_;  // per node: accessor -> first index
  std::optional<CameraSettings> camera_;
  std::optional<glm::dvec3> camera_eye_, camera_forward_;
};

AccessorData GltfReader::accessor(int index, int type, const std::string& what) const {
  if (index < 0 || size_t(index) >= model_.accessors.size())
    fail(what + ": accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = model_.accessors[size_t(index)];
  const std::string name = what + " (accessor " + std::to_string(index) + ")";
  if (a.sparse.isSparse) fail(name + " is sparse; tracelab reads no sparse accessors");
  if (a.type != type) fail(name + " has the wrong element type");
  const size_t component = component_bytes(a.componentType);
  if (component == 0) fail(name + " has an unknown component type");
  if (a.count == 0) return AccessorData{nullptr, 0, component, a.componentType};
  if (a.bufferView < 0 || size_t(a.bufferView) >= model_.bufferViews.size())
    fail(name + " has no buffer view (compressed? tracelab reads plain buffers only)");
  const tinygltf::BufferView& view = model_.bufferViews[size_t(a.bufferView)];
  if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
    fail(name + ": its buffer view names no buffer");
  const size_t buffer_bytes = model_.buffers[size_t(view.buffer)].data.size();
  if (view.byteOffset > buffer_bytes || view.byteLength > buffer_bytes - view.byteOffset)
    fail(name + ": its buffer view (" + std::to_string(view.byteLength) + " bytes at " +
         std::to_string(view.byteOffset) + ") lies outside its buffer of " +
         std::to_string(buffer_bytes) + " bytes");
  const size_t components = type == TINYGLTF_TYPE_VEC3 ? 3 : 1;
  const size_t element = component * components;
  const size_t stride = view.byteStride ? view.byteStride : element;
  if (stride < element) fail(name + ": byte stride " + std::to_string(stride) + " is too small");
  // count <= byteLength first, so (count - 1) * stride cannot overflow.
  if (a.count > view.byteLength || a.byteOffset > view.byteLength ||
      (a.count - 1) * stride + element > view.byteLength - a.byteOffset)
    fail(name + ": " + std::to_string(a.count) + " elements do not fit its buffer view of " +
         std::to_string(view.byteLength) + " bytes");
  return AccessorData{
      model_.buffers[size_t(view.buffer)].data.data() + view.byteOffset + a.byteOffset, a.count,
      stride, a.componentType};
}

uint32_t GltfReader::vertices(int index, const glm::dmat4& world, bool identity,
                              const std::string& what) {
  if (const auto it = vertex_base_.find(index); it != vertex_base_.end()) return it->second;
  const AccessorData data = accessor(index, TINYGLTF_TYPE_VEC3, what + ": POSITION");
  if (data.count && data.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT)
    fail(what + ": POSITION is not float (KHR_mesh_quantization is not read)");
  if (data.count > kMaxSceneVertices - scene_.positions.size())
    fail("more than " + std::to_string(kMaxSceneVertices) + " vertices");
  const uint32_t base = uint32_t(scene_.positions.size());
  for (size_t i = 0; i < data.count; ++i) {
    glm::vec3 p;
    std::memcpy(&p, data.first + i * data.stride, sizeof p);
    if (!identity) p = glm::vec3(world * glm::dvec4(glm::dvec3(p), 1.0));
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(p[c]) || std::fabs(p[c]) > kMaxCoordinate)
        fail(what + ": vertex " + std::to_string(i) + " has coordinate " + number_text(p[c]) +
             (std::isfinite(p[c]) ? ", beyond +-1e12, past which float ray arithmetic overflows"
                                  : ", NaN or infinite"));
    scene_.positions.push_back(p);
  }
  vertex_base_.emplace(index, base);
  return base;
}

uint32_t GltfReader::normals(int index, const glm::dmat3& normal_matrix, bool identity,
                             const std::string& what) {
  if (const auto it = normal_base_.find(index); it != normal_base_.end()) return it->second;
  const AccessorData data = accessor(index, TINYGLTF_TYPE_VEC3, what + ": NORMAL");
  if (data.count && data.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT)
    fail(what + ": NORMAL is not float (KHR_mesh_quantization is not read)");
  const uint32_t base = uint32_t(scene_.normals.size());
  for (size_t i = 0; i < data.count; ++i) {
    glm::vec3 n;
    std::memcpy(&n, data.first + i * data.stride, sizeof n);
    if (!identity) n = glm::vec3(normal_matrix * glm::dvec3(n));
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z))
      fail(what + ": normal " + std::to_string(i) + " is NaN or infinite");
    scene_.normals.push_back(n);
  }
  normal_base_.emplace(index, base);
  return base;
}

std::vector<uint32_t> GltfReader::indices(const tinygltf::Primitive& primitive, size_t vertex_count,
                                          const std::string& what) const {
  std::vector<uint32_t> out;
  if (primitive.indices < 0) {
    out.resize(vertex_count);
    for (size_t i = 0; i < vertex_count; ++i) out[i] = uint32_t(i);
    return out;
  }
  const AccessorData data = accessor(primitive.indices, TINYGLTF_TYPE_SCALAR, what + ": indices");
  out.resize(data.count);
  for (size_t i = 0; i < data.count; ++i) {
    const unsigned char* at = data.first + i * data.stride;
    uint32_t value = 0;
    switch (data.component_type) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        value = *at;
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v16;
        std::memcpy(&v16, at, 2);
        value = v16;
        break;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        std::memcpy(&value, at, 4);
        break;
      default:
        fail(what + ": indices are not unsigned integers");
    }
    if (value >= vertex_count)
      fail(what + ": index " + std::to_string(value) + " is out of range (" +
           std::to_string(vertex_count) + " vertices)");
    out[i] = value;
  }
  return out;
}

// The factors tracelab cannot shade physically are clamped, one warning each.
Material GltfReader::convert_material(const tinygltf::Material& m) {
  Material material;
  material.name = m.name.empty() ? "material" : m.name;
  const auto colour = [&](const std::vector<double>& in, const char* key, float max_value,
                          glm::vec3 fallback, double scale = 1.0) {
    if (in.size() < 3) return fallback;
    glm::vec3 out;
    bool changed = false;
    for (int c = 0; c < 3; ++c) {
      const float value = float(in[size_t(c)] * scale);
      out[c] = std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, max_value);
      changed = changed || !(out[c] == value);
    }
    if (changed)
      warn_(path_ + ": material '" + material.name + "': " + key + " is outside 0 to " +
            number_text(max_value) + "; clamped to " + number_text(out[0]) + " " +
            number_text(out[1]) + " " + number_text(out[2]));
    return out;
  };
  const auto extension_number = [&](const char* extension, const char* key, double fallback) {
    const auto it = m.extensions.find(extension);
    if (it == m.extensions.end() || !it->second.IsObject() || !it->second.Has(key)) return fallback;
    const tinygltf::Value& value = it->second.Get(key);
    return value.IsNumber() ? value.GetNumberAsDouble() : fallback;
  };
  const auto extension_colour = [&](const char* extension, const char* key) {
    std::vector<double> out;
    const auto it = m.extensions.find(extension);
    if (it == m.extensions.end() || !it->second.IsObject() || !it->second.Has(key)) return out;
    const tinygltf::Value& value = it->second.Get(key);
    if (!value.IsArray() || value.ArrayLen() < 3) return out;
    for (int c = 0; c < 3; ++c)
      out.push_back(value.Get(c).IsNumber() ? value.Get(c).GetNumberAsDouble() : 0.0);
    return out;
  };
  const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
  material.diffuse = colour(pbr.baseColorFactor, "baseColorFactor", 1.0f, glm::vec3(1.0f));
  material.emission =
      colour(m.emissiveFactor, "emissiveFactor", kMaxEmission, glm::vec3(0.0f),
             extension_number("KHR_materials_emissive_strength", "emissiveStrength", 1.0));
  const double transmission =
      extension_number("KHR_materials_transmission", "transmissionFactor", 0.0);
  if (transmission > 0.0) {
    material.kind = MaterialKind::dielectric;
    const double ior = extension_number("KHR_materials_ior", "ior", 1.5);
    if (ior >= kMinIndexOfRefraction && ior <= kMaxIndexOfRefraction) {
      material.index_of_refraction = float(ior);
    } else {
      warn_(path_ + ": material '" + material.name + "': ior " + number_text(ior) +
            " is outside 0.001 to 10; using 1.5");
    }
    if (transmission < 1.0)
      features_("partial transmission", "transmissionFactor below 1 is read as clear glass");
  } else if (pbr.metallicFactor == 1.0 && pbr.roughnessFactor == 0.0) {
    material.kind = MaterialKind::mirror;
    const std::vector<double> specular =
        extension_colour("KHR_materials_specular", "specularColorFactor");
    const double factor = extension_number("KHR_materials_specular", "specularFactor", 1.0);
    material.specular =
        specular.empty() ? colour(pbr.baseColorFactor, "baseColorFactor", 1.0f, glm::vec3(1.0f))
                         : colour(specular, "specularColorFactor", 1.0f, glm::vec3(1.0f), factor);
  } else if (pbr.metallicFactor > 0.0) {
    features_("rough metal",
              "metals that are not perfectly smooth (metallic 1, roughness 0) are "
              "shaded as diffuse with their base colour");
  }
  if (pbr.baseColorTexture.index >= 0 || pbr.metallicRoughnessTexture.index >= 0 ||
      m.normalTexture.index >= 0 || m.occlusionTexture.index >= 0 || m.emissiveTexture.index >= 0)
    features_("textures", "textures are ignored; tracelab shades with the material factors");
  if (m.alphaMode != "OPAQUE")
    features_("alpha", "alphaMode " + m.alphaMode + " is ignored; every surface is opaque");
  return material;
}

uint32_t GltfReader::material(int index) {
  if (const auto it = materials_.find(index); it != materials_.end()) return it->second;
  const uint32_t ours = uint32_t(scene_.materials.size());
  if (index >= 0 && size_t(index) < model_.materials.size()) {
    scene_.materials.push_back(convert_material(model_.materials[size_t(index)]));
  } else {
    if (index >= 0) fail("material " + std::to_string(index) + " does not exist");
    scene_.materials.push_back(default_material());
  }
  materials_.emplace(index, ours);
  return ours;
}

void GltfReader::add_mesh(int mesh_index, const glm::dmat4& world) {
  if (mesh_index < 0 || size_t(mesh_index) >= model_.meshes.size())
    fail("mesh " + std::to_string(mesh_index) + " does not exist");
  const tinygltf::Mesh& mesh = model_.meshes[size_t(mesh_index)];
  const bool identity = world == glm::dmat4(1.0);
  const glm::dmat3 linear(world);
  const double determinant = glm::determinant(linear);
  const bool flip = determinant < 0.0;  // a mirroring transform reverses the winding
  const glm::dmat3 normal_matrix =
      determinant != 0.0 ? glm::inverseTranspose(linear) : glm::dmat3(1.0);
  vertex_base_.clear();  // each node places its vertices anew
  normal_base_.clear();
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    const tinygltf::Primitive& primitive = mesh.primitives[p];
    const std::string what =
        "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p);
    if (primitive.mode != kTriangles && primitive.mode != kTriangleStrip &&
        primitive.mode != kTriangleFan) {
      features_("points and lines", "points and lines are ignored; tracelab traces triangles");
      continue;
    }
    for (const auto& [name, _] : primitive.attributes)
      if (name != "POSITION" && name != "NORMAL")
        features_("attribute " + name.substr(0, name.find('_')),
                  "vertex attribute " + name + " (and its kind) is ignored");
    if (!primitive.targets.empty())
      features_("morph targets", "morph targets are ignored; meshes are read at rest");
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) fail(what + " has no POSITION");
    const uint32_t base = vertices(position->second, world, identity, what);
    const size_t vertex_count = model_.accessors[size_t(position->second)].count;
    const auto normal = primitive.attributes.find("NORMAL");
    uint32_t normal_base = kNoNormal;
    if (normal != primitive.attributes.end() && determinant != 0.0) {
      normal_base = normals(normal->second, normal_matrix, identity, what);
      if (model_.accessors[size_t(normal->second)].count != vertex_count)
        fail(what + ": NORMAL and POSITION have different counts");
    }
    const std::vector<uint32_t> corners = indices(primitive, vertex_count, what);
    std::vector<std::array<uint32_t, 3>> triangles;
    if (primitive.mode == kTriangles) {
      if (corners.size() % 3 != 0)
        fail(what + ": " + std::to_string(corners.size()) + " indices, not whole triangles");
      for (size_t i = 0; i + 2 < corners.size(); i += 3)
        triangles.push_back({corners[i], corners[i + 1], corners[i + 2]});
    } else {
      for (size_t i = 0; i + 2 < corners.size(); ++i)
        triangles.push_back(
            primitive.mode == kTriangleFan
                ? std::array<uint32_t, 3>{corners[i + 1], corners[i + 2], corners[0]}
            : i % 2 == 0 ? std::array<uint32_t, 3>{corners[i], corners[i + 1], corners[i + 2]}
                         : std::array<uint32_t, 3>{corners[i + 1], corners[i], corners[i + 2]});
    }
    if (triangles.size() > kMaxSceneTriangles - scene_.triangles.size())
      fail("more than " + std::to_string(kMaxSceneTriangles) + " triangles");
    const uint32_t material_index = material(primitive.material);
    scene_.shapes.push_back(Shape{
        mesh.name.empty() ? "mesh " + std::to_string(mesh_index) : mesh.name, material_index, {}});
    for (std::array<uint32_t, 3> t : triangles) {
      if (flip) std::swap(t[1], t[2]);
      TriangleIndices tri{};
      for (int c = 0; c < 3; ++c) {
        tri.vertex[c] = base + t[size_t(c)];
        tri.normal[c] = normal_base == kNoNormal ? kNoNormal : normal_base + t[size_t(c)];
      }
      tri.material = material_index;
      tri.shape = uint32_t(scene_.shapes.size() - 1);
      scene_.shapes.back().triangles.push_back(uint32_t(scene_.triangles.size()));
      scene_.triangles.push_back(tri);
    }
  }
}

void GltfReader::place_camera(int camera_index, const glm::dmat4& world) {
  if (camera_eye_) {
    features_("more cameras", "cameras after the first are ignored");
    return;
  }
  if (camera_index < 0 || size_t(camera_index) >= model_.cameras.size())
    fail("camera " + std::to_string(camera_index) + " does not exist");
  const tinygltf::Camera& camera = model_.cameras[size_t(camera_index)];
  if (camera.type != "perspective") {
    features_("orthographic", "an orthographic camera is ignored; tracelab's camera is a pinhole");
    return;
  }
  camera_eye_ = glm::dvec3(world * glm::dvec4(0, 0, 0, 1));
  camera_forward_ = glm::dvec3(world * glm::dvec4(0, 0, -1, 0));
  CameraSettings settings;
  settings.up = glm::vec3(glm::dvec3(world * glm::dvec4(0, 1, 0, 0)));
  settings.vertical_fov_degrees = float(camera.perspective.yfov * 180.0 / 3.14159265358979);
  camera_ = settings;
}

void GltfReader::place_light(const tinygltf::Node& node, const glm::dmat4& world) {
  const auto it = node.extensions.find("KHR_lights_punctual");
  if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) return;
  const tinygltf::Value& index_value = it->second.Get("light");
  const int index = index_value.IsNumber() ? index_value.GetNumberAsInt() : -1;
  if (index < 0 || size_t(index) >= model_.lights.size())
    fail("light " + std::to_string(index) + " does not exist");
  const tinygltf::Light& light = model_.lights[size_t(index)];
  if (light.type != "point") {
    features_("light " + light.type,
              light.type + " lights are ignored; tracelab's lights are points");
    return;
  }
  if (light.color.size() >= 3 &&
      (light.color[0] != 1.0 || light.color[1] != 1.0 || light.color[2] != 1.0))
    features_("light colour", "light colours are ignored; tracelab's lights are white");
  PointLight point;
  point.position = glm::vec3(glm::dvec3(world * glm::dvec4(0, 0, 0, 1)));
  point.intensity = float(light.intensity);
  if (!within_light_range(point)) {
    warn_(path_ + ": light " + std::to_string(index) + " (intensity " +
          number_text(light.intensity) +
          ") is outside tracelab's range (a position within +-4e12, intensity 0 to 1e6); ignored");
    return;
  }
  scene_.lights.push_back(point);
}

void GltfReader::warn_ignored_features() {
  for (const std::string& extension : model_.extensionsRequired)
    if (!kReadExtensions.count(extension))
      fail("requires extension " + extension + ", which tracelab does not read");
  for (const std::string& extension : model_.extensionsUsed)
    if (!kReadExtensions.count(extension))
      features_("extension " + extension, "extension " + extension + " is ignored");
  if (!model_.animations.empty()) features_("animations", "animations are ignored");
  if (!model_.skins.empty()) features_("skins", "skins are ignored; meshes are read at rest");
}

Scene GltfReader::read() {
  scene_.source = path_;
  warn_ignored_features();
  // The default scene, else the first, else every node no other node holds.
  std::vector<int> roots;
  if (!model_.scenes.empty()) {
    size_t chosen = model_.defaultScene >= 0 ? size_t(model_.defaultScene) : 0;
    if (chosen >= model_.scenes.size()) fail("scene " + std::to_string(chosen) + " does not exist");
    if (model_.scenes.size() > 1)
      features_("scenes", "scenes other than scene " + std::to_string(chosen) + " are ignored");
    roots = model_.scenes[chosen].nodes;
  } else {
    std::vector<bool> child(model_.nodes.size(), false);
    for (const tinygltf::Node& node : model_.nodes)
      for (int c : node.children)
        if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = true;
    for (size_t n = 0; n < model_.nodes.size(); ++n)
      if (!child[n]) roots.push_back(int(n));
  }
  // Depth first, children in order, without recursion (a hostile file can
  // nest nodes deeper than any stack); a node met twice is a cycle.
  std::vector<bool> visited(model_.nodes.size(), false);
  std::vector<std::pair<int, glm::dmat4>> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::dmat4(1.0));
  while (!stack.empty()) {
    const auto [index, parent] = stack.back();
    stack.pop_back();
    if (index < 0 || size_t(index) >= model_.nodes.size())
      fail("node " + std::to_string(index) + " does not exist");
    if (visited[size_t(index)])
      fail("node " + std::to_string(index) + " is reached twice (a cycle, or two parents)");
    visited[size_t(index)] = true;
    const tinygltf::Node& node = model_.nodes[size_t(index)];
    glm::dmat4 local(1.0);
    if (node.matrix.size() == 16) {
      local = glm::make_mat4(node.matrix.data());
    } else {
      if (node.translation.size() == 3)
        local = glm::translate(local, glm::make_vec3(node.translation.data()));
      if (node.rotation.size() == 4)
        local *= glm::mat4_cast(
            glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
      if (node.scale.size() == 3) local = glm::scale(local, glm::make_vec3(node.scale.data()));
    }
    const glm::dmat4 world = parent * local;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(world[c][r]))
          fail("node " + std::to_string(index) + " has a NaN or infinite transform");
    if (node.mesh >= 0) add_mesh(node.mesh, world);
    if (node.camera >= 0) place_camera(node.camera, world);
    place_light(node, world);
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
      stack.emplace_back(*it, world);
  }
  if (scene_.triangles.empty()) throw InputError("no triangles in " + path_);
  check_scene_extent(scene_);
  if (camera_) {
    // The target: where the view direction passes the scene's centre, so
    // the key light's offset (automatic_view.h) scales with the scene.
    const glm::dvec3 forward = glm::normalize(*camera_forward_);
    const glm::dvec3 centre(scene_.bounds().center());
    const double distance = std::max(glm::dot(centre - *camera_eye_, forward),
                                     1e-3 * double(glm::length(scene_.bounds().extent())));
    camera_->eye = glm::vec3(*camera_eye_);
    camera_->target = glm::vec3(*camera_eye_ + distance * forward);
    try {
      validate_camera(*camera_);
      scene_.camera = camera_;
    } catch (const InputError& e) {
      warn_(path_ + ": its camera is ignored (" + e.what() + "); using the automatic view");
    }
  }
  if (scene_.materials.empty()) scene_.materials.push_back(default_material());
  std::erase_if(scene_.shapes, [](const Shape& s) { return s.triangles.empty(); });
  for (uint32_t s = 0; s < scene_.shapes.size(); ++s)
    for (uint32_t id : scene_.shapes[s].triangles) scene_.triangles[id].shape = s;
  scene_.validate();
  return std::move(scene_);
}

}  // namespace

Scene load_gltf(const std::string& path, const WarningSink& warn) {
  return parse_gltf(read_regular_file(path, "scene", kMaxSceneFileBytes), path, warn);
}

Scene parse_gltf(const std::string& bytes, const std::string& path, const WarningSink& warn) {
  const bool binary = bytes.compare(0, 4, "glTF") == 0;
  if (binary) check_glb_header(bytes, path);
  BufferFiles files;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  loader.SetFsCallbacks({buffer_file_exists, keep_path, read_buffer_file, refuse_write, &files});
  tinygltf::Model model;
  std::string errors, warnings;
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool read = binary ? loader.LoadBinaryFromMemory(&model, &errors, &warnings, data,
                                                         unsigned(bytes.size()), folder)
                           : loader.LoadASCIIFromString(&model, &errors, &warnings, bytes.data(),
                                                        unsigned(bytes.size()), folder);
  std::istringstream lines(warnings);
  std::set<std::string> seen;
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && seen.insert(line).second) warn(path + ": " + line);
  if (!read) {
    while (!errors.empty() && errors.back() == '\n') errors.pop_back();
    std::replace(errors.begin(), errors.end(), '\n', ';');
    throw InputError(path + ": unreadable glTF (" + errors + ")");
  }
  return GltfReader(model, path, warn).read();
}

}  // namespace tracer
