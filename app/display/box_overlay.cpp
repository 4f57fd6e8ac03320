#include "app/display/box_overlay.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tracelab::display {
namespace {

Colour mix(const Colour& a, const Colour& b, float t) {
  const auto channel = [t](uint8_t x, uint8_t y) {
    return uint8_t(std::lround(float(x) + (float(y) - float(x)) * t));
  };
  return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

// The 12 edges of a box: corner pairs that differ along one axis.
void add_box(std::vector<LineVertex>& out, const tracer::Aabb& box, const Colour& c) {
  const auto corner = [&box](int bits) {
    return glm::vec3(bits & 1 ? box.hi.x : box.lo.x, bits & 2 ? box.hi.y : box.lo.y,
                     bits & 4 ? box.hi.z : box.lo.z);
  };
  for (int from = 0; from < 8; ++from)
    for (int axis_bit = 1; axis_bit < 8; axis_bit <<= 1) {
      if (from & axis_bit) continue;
      out.push_back({corner(from), {c.r, c.g, c.b, 255}});
      out.push_back({corner(from | axis_bit), {c.r, c.g, c.b, 255}});
    }
}

}  // namespace

Colour depth_colour(int depth, int min_depth, int max_depth) {
  constexpr Colour kStops[] = {{40, 110, 255}, {40, 230, 110}, {255, 220, 30}, {255, 50, 40}};
  const float t =
      max_depth > min_depth
          ? std::clamp(float(depth - min_depth) / float(max_depth - min_depth), 0.0f, 1.0f)
          : 0.0f;
  const float x = t * 3.0f;
  const int i = std::min(int(x), 2);
  return mix(kStops[i], kStops[i + 1], x - float(i));
}

Colour visit_colour(size_t order, size_t count) {
  const float t = count > 1 ? float(order) / float(count - 1) : 0.0f;
  return mix({255, 255, 255}, {255, 0, 255}, t);
}

tracer::VisitedBoxes shown_visits(const tracer::PixelInspection& inspection, int ray) {
  const tracer::StructureRetrace* column = inspection.current();
  if (!column) return {};
  if (ray >= 0)
    return size_t(ray) < column->rays.size() ? column->rays[size_t(ray)].visited
                                             : tracer::VisitedBoxes{};
  tracer::VisitedBoxes all;
  for (const tracer::RetracedRay& r : column->rays)
    all.insert(all.end(), r.visited.begin(), r.visited.end());
  return all;
}

void BoxOverlay::draw(const ScreenRect& rect, int window_height, const glm::mat4& world_to_clip,
                      const StructureBoxes& tree, const PixelInspector& inspector,
                      const OverlaySettings& settings) {
  const tracer::TreeBoxes& boxes = tree.boxes();
  const TreeKey tree_key{tree.version(), settings.min_depth, settings.max_depth};
  if (settings.boxes && !(tree_key == tree_key_)) {
    tree_key_ = tree_key;
    std::vector<uint32_t> picked = boxes.in_depth_range(settings.min_depth, settings.max_depth);
    cut_ = picked.size() > kMaxOverlayBoxes;
    if (cut_) picked.resize(kMaxOverlayBoxes);  // parents come first: the cut drops the deepest
    std::vector<LineVertex> vertices;
    vertices.reserve(picked.size() * 24);
    for (uint32_t i : picked)
      add_box(vertices, boxes.boxes[i].box,
              depth_colour(boxes.boxes[i].depth, settings.min_depth, settings.max_depth));
    tree_pass_.upload(vertices);
    tree_boxes_ = picked.size();
  }
  const VisitedKey visited_key{inspector.version(), settings.ray};
  if (settings.visited && !(visited_key == visited_key_)) {
    visited_key_ = visited_key;
    std::vector<LineVertex> vertices;
    if (inspector.result() && inspector.result()->current()) {
      const tracer::VisitedBoxes visits = shown_visits(*inspector.result(), settings.ray);
      const tracer::TreeBoxes& inspected = inspector.result()->current()->boxes;
      for (size_t k = 0; k < visits.size(); ++k)
        add_box(vertices, inspected.boxes[visits[k]].box, visit_colour(k, visits.size()));
    }
    visited_pass_.upload(vertices);
  }
  if (settings.boxes) tree_pass_.draw(rect, window_height, world_to_clip);
  if (settings.visited) visited_pass_.draw(rect, window_height, world_to_clip);
}

}  // namespace tracelab::display
