#include "app/viewer/structure_boxes.h"

#include <chrono>
#include <new>
#include <utility>

#include "tracer/base/error.h"
#include "tracer/render/stage_table.h"

namespace tracelab {

StructureBoxes::~StructureBoxes() {
  if (running_.valid()) running_.wait();
}

bool StructureBoxes::update(std::shared_ptr<const tracer::Scene> scene,
                            const tracer::RenderSettings& settings) {
  bool changed = false;
  if (running_.valid() && running_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    try {
      boxes_ = running_.get();
      error_.clear();
    } catch (const tracer::InputError& e) {
      boxes_ = {};
      error_ = e.what();
    } catch (const std::bad_alloc&) {
      boxes_ = {};
      error_ = "out of memory";
    }
    structure_ = running_key_.accel;
    ++version_;
    changed = true;
  }
  if (!scene) return changed;
  const Key key{scene.get(), settings.accel, settings.bvh_depth, settings.leaf_size};
  if (has_key_ && key == key_) return changed;
  if (running_.valid()) return changed;  // the next update starts the new one
  key_ = key;
  has_key_ = true;
  const tracer::AccelKind* kind = tracer::find_accel(settings.accel);
  has_tree_ = kind && kind->uses_tree_settings;
  if (!has_tree_) {
    boxes_ = {};
    structure_ = settings.accel;
    error_.clear();
    ++version_;
    return true;
  }
  running_key_ = key;
  running_ = std::async(std::launch::async, [scene, settings, kind] {
    return kind->build(*scene, settings)->tree_boxes();
  });
  return changed;
}

void StructureBoxes::wait() {
  if (running_.valid()) running_.wait();
}

}  // namespace tracelab
