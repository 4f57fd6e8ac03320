#pragma once
// The boxes of the structure the viewer traces with (tracer::Accel::
// tree_boxes), for the BVH overlay: listed on a thread of its own from a
// structure built there with the same tree settings (the builds are
// deterministic, so it is the frame's tree), again only when the scene, the
// structure or its tree settings change.
#include <cstdint>
#include <future>
#include <memory>
#include <string>

#include "tracer/accel/tree_boxes.h"
#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracelab {

class StructureBoxes {
 public:
  StructureBoxes() = default;
  ~StructureBoxes();  // waits for a listing still running
  StructureBoxes(const StructureBoxes&) = delete;
  StructureBoxes& operator=(const StructureBoxes&) = delete;

  // Once per UI frame while the overlay shows: starts a listing when what
  // the tree depends on changed; takes a finished one. True when boxes() changed.
  bool update(std::shared_ptr<const tracer::Scene> scene, const tracer::RenderSettings& settings);
  void wait();  // tests and scripted runs

  bool listing() const { return running_.valid(); }
  const tracer::TreeBoxes& boxes() const { return boxes_; }
  // The structure the boxes belong to, and whether it has a tree at all
  // (embree, flat and nested have none).
  const std::string& structure() const { return structure_; }
  bool has_tree() const { return has_tree_; }
  const std::string& error() const { return error_; }
  uint64_t version() const { return version_; }  // grows whenever boxes() changes

 private:
  struct Key {
    const tracer::Scene* scene = nullptr;
    std::string accel;
    int bvh_depth = 0, leaf_size = 0;
    bool operator==(const Key&) const = default;
  };

  Key key_;
  bool has_key_ = false;
  std::future<tracer::TreeBoxes> running_;
  Key running_key_;
  tracer::TreeBoxes boxes_;
  std::string structure_;
  bool has_tree_ = false;
  std::string error_;
  uint64_t version_ = 0;
};

}  // namespace tracelab
