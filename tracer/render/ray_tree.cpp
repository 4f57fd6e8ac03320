#include "tracer/render/ray_tree.h"

namespace tracer {

std::span<const NamedValue<RayKind>> ray_kinds() {
  static constexpr NamedValue<RayKind> kRows[] = {
      {RayKind::primary, "primary", "from the camera through the pixel"},
      {RayKind::shadow, "shadow", "from a hit point to a light: is anything in between?"},
      {RayKind::reflection, "reflection", "a mirror's or a glass surface's reflected ray"},
      {RayKind::refraction, "refraction", "the ray a glass surface lets through"},
  };
  return kRows;
}

RayCounts RayTree::counts() const {
  RayCounts counts;
  for (const TracedRay& r : rays_) {
    if (r.kind == RayKind::primary)
      ++counts.primary;
    else if (r.kind == RayKind::shadow)
      ++counts.shadow;
    else
      ++counts.secondary;
  }
  return counts;
}

int RayTree::enter(RayKind kind, const Ray& ray, bool traced, const Hit& hit) {
  TracedRay r;
  r.kind = kind;
  r.parent = kind == RayKind::primary ? kNoParent : parent_;
  r.depth = r.parent == kNoParent ? 0 : rays_[size_t(r.parent)].depth + 1;
  r.sample = sample_;
  r.ray = ray;
  r.traced = traced;
  r.hit = hit;
  rays_.push_back(r);
  const int previous = parent_;
  parent_ = int(rays_.size()) - 1;
  return previous;
}

void RayTree::add_shadow(const Ray& ray, bool traced, bool occluded) {
  TracedRay r;
  r.kind = RayKind::shadow;
  r.parent = parent_;
  r.depth = parent_ == kNoParent ? 0 : rays_[size_t(parent_)].depth;
  r.sample = sample_;
  r.ray = ray;
  r.traced = traced;
  r.occluded = occluded;
  rays_.push_back(r);
}

}  // namespace tracer
