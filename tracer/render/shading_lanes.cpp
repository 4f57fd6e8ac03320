#include "tracer/render/shading_lanes.h"

#include "tracer/geometry/ray_packet_lanes.h"
#include "tracer/geometry/unit_vector.h"

namespace tracer {

namespace {

uint32_t lanes_of(__m256 mask) { return uint32_t(_mm256_movemask_ps(mask)); }

// Lane i of v replaced by value.
void set_lane(Vec3Lanes& v, int i, const glm::vec3& value) {
  glm::vec3 all[RayPacket::kSize];
  v.store(all);
  all[i] = value;
  v = Vec3Lanes::from(all);
}

}  // namespace

SurfaceLanes surface_lanes(const Scene& scene, const RayPacket& packet, const Hit* hits,
                           float ray_offset, OffsetMethod offset) {
  SurfaceLanes s;
  // The hits' corners, normals and barycentrics, lane by lane; a lane without
  // a hit reads zeros. Each lane's pointers are picked, not skipped over
  // (5.6% fewer instructions here than with a `continue` per lane, callgrind).
  static const glm::vec3 kZero(0.0f);
  static const TriangleIndices kNoRecord{};  // stands in when the scene has no triangle
  const TriangleIndices* records = scene.triangles.empty() ? &kNoRecord : scene.triangles.data();
  const glm::vec3 *direction[8], *p0[8], *p1[8], *p2[8], *n0[8], *n1[8], *n2[8];
  alignas(32) float u[8], v[8];
  uint32_t smooth = 0;  // lanes whose triangle has vertex normals
  for (int i = 0; i < RayPacket::kSize; ++i) {
    const bool in_packet = i < packet.count;
    const bool found = in_packet && hits[i].found();
    direction[i] = in_packet ? &packet.rays[i].direction : &kZero;
    // A lane without a hit reads record 0 (or kNoRecord), whose pointers it discards.
    const TriangleIndices& tri = records[found ? hits[i].triangle : 0];
    s.found |= uint32_t(found) << i;
    s.material[i] = found ? scene.materials.data() + tri.material : nullptr;
    p0[i] = found ? scene.positions.data() + tri.vertex[0] : &kZero;
    p1[i] = found ? scene.positions.data() + tri.vertex[1] : &kZero;
    p2[i] = found ? scene.positions.data() + tri.vertex[2] : &kZero;
    u[i] = found ? hits[i].u : 0.0f;
    v[i] = found ? hits[i].v : 0.0f;
    const bool has_normals = found && tri.normal[0] != kNoNormal;
    smooth |= uint32_t(has_normals) << i;
    n0[i] = has_normals ? scene.normals.data() + tri.normal[0] : &kZero;
    n1[i] = has_normals ? scene.normals.data() + tri.normal[1] : &kZero;
    n2[i] = has_normals ? scene.normals.data() + tri.normal[2] : &kZero;
  }
  const __m256 u_lanes = _mm256_load_ps(u), v_lanes = _mm256_load_ps(v);
  s.direction = Vec3Lanes::gather(direction);
  const Vec3Lanes corner = Vec3Lanes::gather(p0);
  const Vec3Lanes e1 = Vec3Lanes::gather(p1) - corner;
  const Vec3Lanes e2 = Vec3Lanes::gather(p2) - corner;
  // The hit point from barycentrics: more accurate than origin + t * direction.
  s.point = corner + u_lanes * e1 + v_lanes * e2;

  // unit_vector(cross(e1, e2), -direction): glm's normalize where the squared
  // length is in range, the scalar function itself in the other lanes.
  const Vec3Lanes c = cross(e1, e2);
  const __m256 squared = dot(c, c);
  const __m256 in_range = _mm256_and_ps(_mm256_cmp_ps(squared, _mm256_set1_ps(1e-30f), _CMP_GT_OQ),
                                        _mm256_cmp_ps(squared, _mm256_set1_ps(1e30f), _CMP_LT_OQ));
  s.geometric = _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_sqrt_ps(squared)) * c;
  for (uint32_t out = s.found & ~lanes_of(in_range); out != 0; out &= out - 1) {
    const int i = __builtin_ctz(out);
    glm::vec3 cs[8];
    c.store(cs);
    set_lane(s.geometric, i, unit_vector(cs[i], -*direction[i]));
  }
  s.front = _mm256_cmp_ps(dot(s.geometric, s.direction), _mm256_setzero_ps(), _CMP_LT_OQ);
  s.geometric = select(-s.geometric, s.geometric, s.front);  // two-sided: face the viewer

  // The shading normal: the vertex normals interpolated, where there are any
  // and they do not cancel out.
  s.normal = s.geometric;
  if (smooth != 0) {
    const __m256 w = _mm256_sub_ps(_mm256_sub_ps(_mm256_set1_ps(1.0f), u_lanes), v_lanes);
    const Vec3Lanes sum = w * Vec3Lanes::gather(n0) + u_lanes * Vec3Lanes::gather(n1) +
                          v_lanes * Vec3Lanes::gather(n2);
    const __m256 length = _mm256_sqrt_ps(dot(sum, sum));
    Vec3Lanes n = sum / length;
    n = select(n, -n, _mm256_cmp_ps(dot(n, s.geometric), _mm256_setzero_ps(), _CMP_LT_OQ));
    const __m256 use =
        _mm256_and_ps(lane_mask(smooth), _mm256_cmp_ps(length, _mm256_setzero_ps(), _CMP_GT_OQ));
    s.normal = select(s.normal, n, use);
  }

  if (offset == OffsetMethod::epsilon) {
    // p + epsilon * n, and p + epsilon * -n below.
    const Vec3Lanes step = _mm256_set1_ps(ray_offset) * s.geometric;
    s.above = s.point + step;
    s.below = s.point + -step;
  } else {
    const float size = ray_offset * 1e4f;  // ray_offset is 1e-4 of the scene's size
    glm::vec3 points[8], normals[8], above[8], below[8];
    s.point.store(points);
    s.geometric.store(normals);
    for (int i = 0; i < RayPacket::kSize; ++i) {
      above[i] = offset_origin(offset, points[i], normals[i], ray_offset, size);
      below[i] = offset_origin(offset, points[i], -normals[i], ray_offset, size);
    }
    s.above = Vec3Lanes::from(above);
    s.below = Vec3Lanes::from(below);
  }
  return s;
}

BounceLanes bounce_lanes(const SurfaceLanes& s) {
  BounceLanes b;
  uint32_t dielectric = 0;
  alignas(32) float index_of_refraction[8];
  for (int i = 0; i < RayPacket::kSize; ++i) {
    index_of_refraction[i] = 1.0f;
    if (!(s.found >> i & 1u)) continue;
    const Material& material = *s.material[i];
    if (material.kind == MaterialKind::diffuse) continue;
    b.reflects |= 1u << i;
    if (material.kind != MaterialKind::dielectric) continue;
    dielectric |= 1u << i;
    index_of_refraction[i] = material.index_of_refraction;
  }
  if (b.reflects == 0) return b;

  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  const __m256 inverse_length = _mm256_div_ps(one, _mm256_sqrt_ps(dot(s.direction, s.direction)));
  const Vec3Lanes d = inverse_length * s.direction;  // glm::normalize
  // std::min(1, x) is x < 1 ? x : 1, as minps(x, 1), NaN included.
  const __m256 cos_i = _mm256_min_ps(_mm256_xor_ps(dot(d, s.normal), _mm256_set1_ps(-0.0f)), one);
  b.reflected = d + _mm256_mul_ps(_mm256_set1_ps(2.0f), cos_i) * s.normal;
  if (dielectric == 0) return b;

  // Dielectric: exact Fresnel for unpolarised light, total internal reflection.
  const __m256 ior = _mm256_load_ps(index_of_refraction);
  const __m256 eta = _mm256_blendv_ps(ior, _mm256_div_ps(one, ior), s.front);
  // std::max(0, x) is 0 < x ? x : 0, as maxps(x, 0).
  const __m256 sin2_t =
      _mm256_mul_ps(_mm256_mul_ps(eta, eta),
                    _mm256_max_ps(_mm256_sub_ps(one, _mm256_mul_ps(cos_i, cos_i)), zero));
  const uint32_t total = lanes_of(_mm256_cmp_ps(sin2_t, one, _CMP_GE_OQ));
  b.total = dielectric & total;
  b.refracts = dielectric & ~total;
  if (b.refracts == 0) return b;
  const __m256 cos_t = _mm256_sqrt_ps(_mm256_sub_ps(one, sin2_t));
  const __m256 eta_cos_i = _mm256_mul_ps(eta, cos_i);
  const __m256 eta_cos_t = _mm256_mul_ps(eta, cos_t);
  const __m256 r_s =
      _mm256_div_ps(_mm256_sub_ps(eta_cos_i, cos_t), _mm256_add_ps(eta_cos_i, cos_t));
  const __m256 r_p =
      _mm256_div_ps(_mm256_sub_ps(cos_i, eta_cos_t), _mm256_add_ps(cos_i, eta_cos_t));
  const __m256 f = _mm256_mul_ps(_mm256_set1_ps(0.5f),
                                 _mm256_add_ps(_mm256_mul_ps(r_s, r_s), _mm256_mul_ps(r_p, r_p)));
  // std::clamp(f, 0, 1): 0 where f < 0, 1 where 1 < f, f otherwise (NaN too).
  b.fresnel = _mm256_blendv_ps(f, zero, _mm256_cmp_ps(f, zero, _CMP_LT_OQ));
  b.fresnel = _mm256_blendv_ps(b.fresnel, one, _mm256_cmp_ps(one, f, _CMP_LT_OQ));
  b.refracted = eta * d + _mm256_sub_ps(eta_cos_i, cos_t) * s.normal;
  return b;
}

}  // namespace tracer
