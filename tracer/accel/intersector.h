#pragma once
// Which ray-triangle test the exact structures use. Every exact structure
// runs the chosen test with the same inputs, so the stages still agree bit for
// bit with each other for either choice.
#include <optional>
#include <string_view>

namespace tracer {

enum class Intersector {
  moller_trumbore,  // triangle_intersect.h: fast; a ray can slip through a shared edge
  watertight,       // watertight_intersect.h: Woop, Benthin & Wald 2013; no ray slips through
};

inline const char* intersector_name(Intersector intersector) {
  return intersector == Intersector::watertight ? "watertight" : "mt";
}

inline std::optional<Intersector> parse_intersector(std::string_view name) {
  if (name == "mt") return Intersector::moller_trumbore;
  if (name == "watertight") return Intersector::watertight;
  return std::nullopt;
}

}  // namespace tracer
