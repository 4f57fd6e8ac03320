#include "tracer/render/whitted_shader.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <optional>

#include "tracer/geometry/ray_packet_lanes.h"
#include "tracer/geometry/unit_vector.h"
#include "tracer/geometry/vec3_lanes.h"
#include "tracer/render/ray_tree.h"
#include "tracer/render/shading_lanes.h"

namespace tracer {

WhittedShader::WhittedShader(const Scene& scene, const Accel& accel,
                             const ShadingSettings& settings)
    : scene_(scene),
      accel_(accel),
      settings_(settings),
      secondary_rays_(scene.has_secondary_rays() && settings.bounces > 0) {}

namespace {

// No ray that is not finite enters a structure: a NaN compares false with
// every box, and traversal code must never have to guess what that means.
// Inputs are bounded (scene coordinates, the camera) so none should arise;
// this is the last line, and it costs a few compares per ray.
bool traceable(const Ray& ray) { return is_finite(ray.origin) && is_finite(ray.direction); }

// What a sample may add to a pixel. A surface that touches an area light
// divides by a distance squared near 0, and inf times a colour's 0 is NaN:
// such a sample counts as black, and any other is capped far below float's
// overflow, so 65536 of them still sum to a finite value. Every ordinary
// sample passes unchanged, bit for bit. Inlined by force: with the ray
// tree's second call in trace_primary, g++ made it a call, 0.4% more
// instructions for an octree frame (callgrind).
[[gnu::always_inline]] inline glm::vec3 bounded_radiance(const glm::vec3& c) {
  constexpr float kMaxRadiance = 1e30f;
  if (!(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b))) return glm::vec3(0.0f);
  return glm::min(c, glm::vec3(kMaxRadiance));
}

// The shadow ray from a surface point to a point light and the cosine it
// weighs by; none when the light is at the point or behind the surface (no
// shadow ray needed). The unnormalised direction reaches the light at t = 1.
struct LightRay {
  Ray shadow;
  float cosine;
};
std::optional<LightRay> light_ray(const PointLight& light, const glm::vec3& point,
                                  const glm::vec3& normal, const glm::vec3& shadow_origin) {
  const glm::vec3 to_light = light.position - point;
  const float distance = glm::length(to_light);
  if (!(distance > 0.0f)) return std::nullopt;
  const glm::vec3 l = to_light / distance;
  const float cosine = glm::dot(normal, l);
  if (!(cosine > 0.0f)) return std::nullopt;
  Ray shadow;
  shadow.origin = shadow_origin;
  shadow.direction = light.position - shadow_origin;
  shadow.t_min = 0.0f;
  shadow.t_max = 1.0f;
  return LightRay{shadow, cosine};
}

}  // namespace

glm::vec3 WhittedShader::trace_primary(const Ray& ray, RayCounts& rays,
                                       TraversalCounters& traversal, SampleStream* samples,
                                       RayTree* tree) const {
  ++rays.primary;
  Path path{rays, traversal, samples, tree};
  if (tree) [[unlikely]]
    return bounded_radiance(trace_recorded(ray, 0, RayKind::primary, path));
  if (!traceable(ray)) return glm::vec3(0.0f);
  const Hit hit = accel_.closest_hit(ray, traversal);
  return hit.found() ? bounded_radiance(shade(ray, hit, 0, path)) : glm::vec3(0.0f);
}

// Inlined by force: as a call (g++'s choice) it cost the packet frame 2%
// more instructions, a Bounces copied out per hit (callgrind).
[[gnu::always_inline]] inline WhittedShader::Bounces WhittedShader::bounces_of(const Ray& ray,
                                                                               const Surface& s) {
  const Material& material = *s.material;
  Bounces b;
  if (material.kind == MaterialKind::diffuse) return b;
  const glm::vec3 d = glm::normalize(ray.direction);
  const float cos_i = std::min(1.0f, -glm::dot(d, s.normal));
  b.reflected.origin = s.above;
  b.reflected.direction = d + 2.0f * cos_i * s.normal;
  if (material.kind == MaterialKind::mirror) {
    b.kind = BounceKind::mirror;
    return b;
  }
  // Dielectric: exact Fresnel for unpolarised light, total internal reflection.
  const float eta = s.front ? 1.0f / material.index_of_refraction : material.index_of_refraction;
  const float sin2_t = eta * eta * std::max(0.0f, 1.0f - cos_i * cos_i);
  if (sin2_t >= 1.0f) {
    b.kind = BounceKind::total_reflection;
    return b;
  }
  const float cos_t = std::sqrt(1.0f - sin2_t);
  const float r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  const float r_p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  b.kind = BounceKind::fresnel;
  b.fresnel = std::clamp(0.5f * (r_s * r_s + r_p * r_p), 0.0f, 1.0f);
  b.refracted.origin = s.below;
  b.refracted.direction = eta * d + (eta * cos_i - cos_t) * s.normal;
  return b;
}

void WhittedShader::shade_primary_packet(const RayPacket& packet, const Hit* hits,
                                         glm::vec3* colours, RayCounts& rays,
                                         TraversalCounters& traversal) const {
  Path path{rays, traversal, nullptr, nullptr};
  rays.primary += uint64_t(packet.count);
  shade_packet(packet, hits, 0, colours, path);
  for (int i = 0; i < packet.count; ++i) colours[i] = bounded_radiance(colours[i]);
}

void WhittedShader::shade_packet(const RayPacket& packet, const Hit* hits, int depth,
                                 glm::vec3* colours, Path& path) const {
  // shade() lane by lane, its arithmetic in lanes (shading_lanes.h).
  const SurfaceLanes s =
      surface_lanes(scene_, packet, hits, settings_.ray_offset, settings_.offset);
  static const glm::vec3 kBlack(0.0f);
  const glm::vec3 *diffuse[RayPacket::kSize], *emission[RayPacket::kSize];
  uint32_t lit = 0;  // the hits of a diffuse colour
  for (int i = 0; i < RayPacket::kSize; ++i) {
    diffuse[i] = emission[i] = &kBlack;
    if (!(s.found >> i & 1u)) continue;
    emission[i] = &s.material[i]->emission;
    diffuse[i] = &s.material[i]->diffuse;
    if (*diffuse[i] != glm::vec3(0.0f)) lit |= 1u << i;
  }
  // direct_light() of the lit lanes, their shadow rays to each light as a packet.
  Vec3Lanes direct = Vec3Lanes::broadcast(glm::vec3(settings_.ambient));
  const __m256 zero = _mm256_setzero_ps();
  for (const PointLight& light : settings_.lights) {
    if (lit == 0) break;
    // light_ray(), lane by lane.
    const Vec3Lanes position = Vec3Lanes::broadcast(light.position);
    const Vec3Lanes to_light = position - s.point;
    const __m256 distance = _mm256_sqrt_ps(dot(to_light, to_light));
    const __m256 cosine = dot(s.normal, to_light / distance);
    const uint32_t cast =
        lit & uint32_t(_mm256_movemask_ps(_mm256_and_ps(_mm256_cmp_ps(distance, zero, _CMP_GT_OQ),
                                                        _mm256_cmp_ps(cosine, zero, _CMP_GT_OQ))));
    if (cast == 0) continue;
    path.rays.shadow += uint64_t(__builtin_popcount(cast));
    const Vec3Lanes to_light_from_origin = position - s.above;
    // A ray that is not finite never reaches its light, as in reaches_light().
    const uint32_t traced = cast & uint32_t(_mm256_movemask_ps(_mm256_and_ps(
                                       finite_lanes(s.above), finite_lanes(to_light_from_origin))));
    uint32_t reached = 0;
    if (traced != 0) {
      const __m256 columns[8] = {s.above.x,
                                 s.above.y,
                                 s.above.z,
                                 to_light_from_origin.x,
                                 to_light_from_origin.y,
                                 to_light_from_origin.z,
                                 zero,
                                 _mm256_set1_ps(1.0f)};  // the light is at t = 1
      RayPacket shadows;
      append_packet_rays(columns, traced, shadows);
      const uint32_t occluded = accel_.occluded_packet(shadows, path.traversal);
      int j = 0;
      for (uint32_t mask = traced; mask != 0; mask &= mask - 1, ++j)
        if (!(occluded >> j & 1u)) reached |= 1u << __builtin_ctz(mask);
    }
    const __m256 gain = _mm256_mul_ps(_mm256_set1_ps(light.intensity), cosine);
    direct = select(direct,
                    {_mm256_add_ps(direct.x, gain), _mm256_add_ps(direct.y, gain),
                     _mm256_add_ps(direct.z, gain)},
                    lane_mask(reached));
  }
  const Vec3Lanes emitted = Vec3Lanes::gather(emission);
  const Vec3Lanes colour =
      select(emitted, emitted + Vec3Lanes::gather(diffuse) * direct, lane_mask(lit));
  glm::vec3 shaded[RayPacket::kSize];
  colour.store(shaded);
  for (int i = 0; i < packet.count; ++i)
    colours[i] = s.found >> i & 1u ? shaded[i] : glm::vec3(0.0f);
  if (!secondary_rays_ || depth >= settings_.bounces) return;

  // add_bounces() lane by lane: the lanes' reflected rays as one packet, their
  // refracted rays as another, traced and shaded a bounce deeper together.
  const BounceLanes b = bounce_lanes(s);
  if (b.reflects == 0) return;
  glm::vec3 reflected_colour[RayPacket::kSize], refracted_colour[RayPacket::kSize];
  int reflected_index[RayPacket::kSize], refracted_index[RayPacket::kSize];
  const __m256 infinity = _mm256_set1_ps(kInfinity);
  {
    const __m256 columns[8] = {s.above.x,     s.above.y,     s.above.z, b.reflected.x,
                               b.reflected.y, b.reflected.z, zero,      infinity};
    RayPacket reflected;
    append_packet_rays(columns, b.reflects, reflected);
    trace_packet(reflected, depth + 1, reflected_colour, path);
  }
  if (b.refracts != 0) {
    const __m256 columns[8] = {s.below.x,     s.below.y,     s.below.z, b.refracted.x,
                               b.refracted.y, b.refracted.z, zero,      infinity};
    RayPacket refracted;
    append_packet_rays(columns, b.refracts, refracted);
    trace_packet(refracted, depth + 1, refracted_colour, path);
  }
  // Each lane's rays are at its rank among the lanes that cast them.
  for (uint32_t mask = b.reflects, k = 0; mask != 0; mask &= mask - 1, ++k)
    reflected_index[__builtin_ctz(mask)] = int(k);
  for (uint32_t mask = b.refracts, k = 0; mask != 0; mask &= mask - 1, ++k)
    refracted_index[__builtin_ctz(mask)] = int(k);
  alignas(32) float fresnel[RayPacket::kSize];
  _mm256_store_ps(fresnel, b.fresnel);
  for (uint32_t mask = b.reflects; mask != 0; mask &= mask - 1) {
    const int i = __builtin_ctz(mask);
    const glm::vec3& reflection = reflected_colour[reflected_index[i]];
    if (b.refracts >> i & 1u)
      colours[i] = colours[i] + fresnel[i] * reflection +
                   (1.0f - fresnel[i]) * refracted_colour[refracted_index[i]];
    else if (b.total >> i & 1u)
      colours[i] = colours[i] + reflection;
    else  // a mirror
      colours[i] = colours[i] + s.material[i]->specular * reflection;
  }
}

void WhittedShader::trace_packet(const RayPacket& packet, int depth, glm::vec3* colours,
                                 Path& path) const {
  path.rays.secondary += uint64_t(packet.count);
  uint32_t traceable_lanes = 0;
  for (int i = 0; i < packet.count; ++i)
    if (traceable(packet.rays[i])) traceable_lanes |= 1u << i;
  if (traceable_lanes == (1u << packet.count) - 1u) {  // the usual case: all of them
    trace_traceable_packet(packet, depth, colours, path);
    return;
  }
  // The packet's traceable rays; the others are black, as in trace().
  RayPacket traced;
  int lane_of[RayPacket::kSize];
  for (int i = 0; i < packet.count; ++i) {
    colours[i] = glm::vec3(0.0f);
    if (!(traceable_lanes >> i & 1u)) continue;
    lane_of[traced.count] = i;
    traced.rays[traced.count++] = packet.rays[i];
  }
  if (traced.count == 0) return;
  glm::vec3 shaded[RayPacket::kSize];
  trace_traceable_packet(traced, depth, shaded, path);
  for (int j = 0; j < traced.count; ++j) colours[lane_of[j]] = shaded[j];
}

void WhittedShader::trace_traceable_packet(const RayPacket& packet, int depth, glm::vec3* colours,
                                           Path& path) const {
  Hit hits[RayPacket::kSize];
  if (packet.count >= kMinSecondaryPacket) {
    accel_.closest_hit_packet(packet, hits, path.traversal);
  } else {
    for (int j = 0; j < packet.count; ++j)
      hits[j] = accel_.closest_hit(packet.rays[j], path.traversal);
  }
  shade_packet(packet, hits, depth, colours, path);
}

glm::vec3 WhittedShader::trace(const Ray& ray, int depth, RayKind kind, Path& path) const {
  ++path.rays.secondary;
  if (path.tree) [[unlikely]]
    return trace_recorded(ray, depth, kind, path);
  if (!traceable(ray)) return glm::vec3(0.0f);
  const Hit hit = accel_.closest_hit(ray, path.traversal);
  return hit.found() ? shade(ray, hit, depth, path) : glm::vec3(0.0f);
}

glm::vec3 WhittedShader::trace_recorded(const Ray& ray, int depth, RayKind kind, Path& path) const {
  const bool traced = traceable(ray);
  const Hit hit = traced ? accel_.closest_hit(ray, path.traversal) : Hit{};
  const int parent = path.tree->enter(kind, ray, traced, hit);  // the parent of what shade() casts
  const glm::vec3 colour = hit.found() ? shade(ray, hit, depth, path) : glm::vec3(0.0f);
  path.tree->leave(parent);
  return colour;
}

// Inlined by force: out of line, g++'s choice beside area_light, it cost an
// area-light frame 0.8% more instructions (callgrind).
[[gnu::always_inline]] inline bool WhittedShader::reaches_light(const Ray& shadow,
                                                                Path& path) const {
  const bool traced = traceable(shadow);
  const bool occluded = traced && accel_.occluded(shadow, path.traversal);
  if (path.tree) [[unlikely]]
    path.tree->add_shadow(shadow, traced, occluded);
  return traced && !occluded;
}

glm::vec3 WhittedShader::area_light(const glm::vec3& normal, const glm::vec3& shadow_origin,
                                    Path& path) const {
  glm::vec3 sum(0.0f);
  const int n = settings_.light_samples;
  for (int i = 0; i < n; ++i) {
    const float u0 = path.samples->next(), u1 = path.samples->next(), u2 = path.samples->next();
    const LightSample light = settings_.area_lights->sample(u0, u1, u2);
    const glm::vec3 to_light = light.position - shadow_origin;
    const float distance2 = glm::dot(to_light, to_light);
    if (!(distance2 > 0.0f)) continue;
    const glm::vec3 l = to_light / std::sqrt(distance2);
    const float cos_surface = glm::dot(normal, l);
    const float cos_light = std::fabs(glm::dot(light.normal, l));
    if (!(cos_surface > 0.0f) || !(cos_light > 0.0f)) continue;
    Ray shadow;
    shadow.origin = shadow_origin;
    shadow.direction = to_light;
    shadow.t_min = 0.0f;
    shadow.t_max = 1.0f - 1e-4f;  // short of the emitter, which must not shadow itself
    ++path.rays.shadow;
    if (reaches_light(shadow, path))
      sum += light.emission * (cos_surface * cos_light / (distance2 * light.pdf_area));
  }
  return sum * (1.0f / (float(M_PI) * float(n)));
}

glm::vec3 WhittedShader::direct_light(const glm::vec3& point, const glm::vec3& normal,
                                      const glm::vec3& shadow_origin, Path& path) const {
  glm::vec3 sum(settings_.ambient);
  if (settings_.light_samples > 0 && settings_.area_lights && path.samples)
    return sum + area_light(normal, shadow_origin, path);
  RayCounts& rays = path.rays;
  for (const PointLight& light : settings_.lights) {
    const std::optional<LightRay> ray = light_ray(light, point, normal, shadow_origin);
    if (!ray) continue;
    ++rays.shadow;
    if (reaches_light(ray->shadow, path)) sum += light.intensity * ray->cosine;
  }
  return sum;
}

WhittedShader::Surface WhittedShader::surface(const Ray& ray, const Hit& hit) const {
  const TriangleIndices& tri = scene_.triangles[hit.triangle];
  Surface s;
  s.material = &scene_.materials[tri.material];
  const glm::vec3 p0 = scene_.positions[tri.vertex[0]];
  const glm::vec3 e1 = scene_.positions[tri.vertex[1]] - p0;
  const glm::vec3 e2 = scene_.positions[tri.vertex[2]] - p0;
  // The hit point from barycentrics: more accurate than origin + t * direction.
  s.point = p0 + hit.u * e1 + hit.v * e2;

  s.geometric = unit_vector(glm::cross(e1, e2), -ray.direction);
  s.front = glm::dot(s.geometric, ray.direction) < 0.0f;  // entering, for glass
  if (!s.front) s.geometric = -s.geometric;               // two-sided: face the viewer
  s.normal = s.geometric;
  if (tri.normal[0] != kNoNormal) {
    const float w = 1.0f - hit.u - hit.v;
    const glm::vec3 smooth = w * scene_.normals[tri.normal[0]] +
                             hit.u * scene_.normals[tri.normal[1]] +
                             hit.v * scene_.normals[tri.normal[2]];
    const float length = glm::length(smooth);
    if (length > 0.0f) {
      s.normal = smooth / length;
      if (glm::dot(s.normal, s.geometric) < 0.0f) s.normal = -s.normal;
    }
  }
  const float size = settings_.ray_offset * 1e4f;  // ray_offset is 1e-4 of the scene's size
  s.above = offset_origin(settings_.offset, s.point, s.geometric, settings_.ray_offset, size);
  s.below = offset_origin(settings_.offset, s.point, -s.geometric, settings_.ray_offset, size);
  return s;
}

glm::vec3 WhittedShader::shade(const Ray& ray, const Hit& hit, int depth, Path& path) const {
  const Surface s = surface(ray, hit);
  glm::vec3 colour = s.material->emission;
  if (s.material->diffuse != glm::vec3(0.0f))
    colour += s.material->diffuse * direct_light(s.point, s.normal, s.above, path);
  return add_bounces(ray, s, colour, depth, path);
}

glm::vec3 WhittedShader::add_bounces(const Ray& ray, const Surface& s, glm::vec3 colour, int depth,
                                     Path& path) const {
  if (!secondary_rays_ || depth >= settings_.bounces) return colour;
  const Bounces b = bounces_of(ray, s);
  switch (b.kind) {
    case BounceKind::none:
      return colour;
    case BounceKind::mirror:
      return colour +
             s.material->specular * trace(b.reflected, depth + 1, RayKind::reflection, path);
    case BounceKind::total_reflection:
      return colour + trace(b.reflected, depth + 1, RayKind::reflection, path);
    case BounceKind::fresnel:
      break;
  }
  return colour + b.fresnel * trace(b.reflected, depth + 1, RayKind::reflection, path) +
         (1.0f - b.fresnel) * trace(b.refracted, depth + 1, RayKind::refraction, path);
}

}  // namespace tracer
