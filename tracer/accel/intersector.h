#pragma once
// Which ray-triangle test the exact structures use. Every exact structure
// runs the chosen test with the same inputs, so the stages still agree bit for
// bit with each other for either choice.
#include <optional>
#include <span>
#include <string_view>

#include "tracer/base/name_table.h"

namespace tracer {

enum class Intersector {
  moller_trumbore,  // triangle_intersect.h: fast; a ray can slip through a shared edge
  watertight,       // watertight_intersect.h: Woop, Benthin & Wald 2013; no ray slips through
};

// --intersector, the panel's triangle test row and the stats' "intersector".
inline std::span<const NamedValue<Intersector>> intersectors() {
  static constexpr NamedValue<Intersector> kRows[] = {
      {Intersector::moller_trumbore, "mt",
       "Moller-Trumbore: fast, but a ray can slip through a shared edge"},
      {Intersector::watertight, "watertight", "Woop, Benthin & Wald 2013: no ray slips through"},
  };
  return kRows;
}

inline const char* intersector_name(Intersector intersector) {
  return name_of(intersectors(), intersector);
}

inline std::optional<Intersector> parse_intersector(std::string_view name) {
  const NamedValue<Intersector>* row = find_by_name(intersectors(), name);
  return row ? std::optional(row->value) : std::nullopt;
}

}  // namespace tracer
