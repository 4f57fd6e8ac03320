#pragma once
// The BVH drawn over the traced image: the boxes of the structure on screen
// within a depth range, coloured by depth, and the boxes the inspected
// pixel's ray visited, coloured by visit order (white first, then towards
// magenta), drawn last so they stay on top. Each box is its 12 edges,
// projected with the frame's camera (line_pass.h).
#include <cstdint>
#include <glm/mat4x4.hpp>

#include "app/display/line_pass.h"
#include "app/display/screen_rect.h"
#include "app/viewer/pixel_inspector.h"
#include "app/viewer/structure_boxes.h"

namespace tracelab::display {

inline constexpr int kMaxOverlayDepth = 64;  // deeper than any tree the builders make

struct OverlaySettings {
  bool boxes = false;  // the panel's "BVH overlay": the structure's boxes
  int min_depth = 0;   // root = 0
  int max_depth = 3;
  bool visited = true;  // the inspected pixel's visited boxes
  int ray = 0;          // whose: a ray of the inspection's tree; -1 every ray
};

// At most this many boxes of the tree are drawn (a big scene's whole tree
// would be a few million segments); the panel says when it cuts.
inline constexpr size_t kMaxOverlayBoxes = 200000;

struct Colour {
  uint8_t r, g, b;
  bool operator==(const Colour&) const = default;
};
// Blue at min_depth through green and yellow to red at max_depth.
Colour depth_colour(int depth, int min_depth, int max_depth);
// White for the first visited box, towards magenta for the last of count.
Colour visit_colour(size_t order, size_t count);

// The boxes of the inspection's structure (the one its frame traced with)
// that ray (-1: every ray, one after the other) visited, in order.
tracer::VisitedBoxes shown_visits(const tracer::PixelInspection& inspection, int ray);

class BoxOverlay {
 public:
  // Uploads what changed since the last draw, then draws.
  void draw(const ScreenRect& rect, int window_height, const glm::mat4& world_to_clip,
            const StructureBoxes& tree, const PixelInspector& inspector,
            const OverlaySettings& settings);
  size_t tree_boxes_drawn() const { return tree_boxes_; }
  bool cut() const { return cut_; }  // more boxes in the range than kMaxOverlayBoxes

 private:
  LinePass tree_pass_, visited_pass_;
  struct TreeKey {
    uint64_t version = ~0ull;
    int min_depth = 0, max_depth = 0;
    bool operator==(const TreeKey&) const = default;
  } tree_key_;
  struct VisitedKey {
    uint64_t version = ~0ull;
    int ray = 0;
    bool operator==(const VisitedKey&) const = default;
  } visited_key_;
  size_t tree_boxes_ = 0;
  bool cut_ = false;
};

}  // namespace tracelab::display
