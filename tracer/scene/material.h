#pragma once
// The few material kinds the OBJ/MTL files we load actually use.
#include <glm/vec3.hpp>
#include <string>

namespace tracer {

enum class MaterialKind {
  diffuse,     // illum 0-2 and anything unknown: Lambert with Kd
  mirror,      // illum 3 and 5: perfect reflection weighted by Ks
  dielectric,  // illum 4, 6 and 7: Fresnel-weighted reflection and refraction (Ni)
};

// The physical range of what an MTL file may say; the loader clamps beyond.
inline constexpr float kMaxEmission = 1e6f;             // Ke: bright, and far from overflow
inline constexpr float kMinIndexOfRefraction = 0.001f;  // Ni: MTL's own range
inline constexpr float kMaxIndexOfRefraction = 10.0f;

struct Material {
  std::string name = "default";
  MaterialKind kind = MaterialKind::diffuse;
  glm::vec3 diffuse{0.5f};           // Kd
  glm::vec3 specular{0.0f};          // Ks: the mirror's reflectance
  glm::vec3 emission{0.0f};          // Ke: shown as emitted colour
  float index_of_refraction = 1.5f;  // Ni, for dielectrics

  bool is_emissive() const { return emission.x > 0.0f || emission.y > 0.0f || emission.z > 0.0f; }
  bool casts_secondary_rays() const { return kind != MaterialKind::diffuse; }
};

// What a mesh viewer shows when the MTL is missing or names no such material.
inline Material default_material() { return Material{}; }

}  // namespace tracer
