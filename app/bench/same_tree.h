#pragma once
// Whether two builds of one structure are the same tree, for the bench's
// build checks (a parallel build must give the sequential tree).
#include <optional>

#include "tracer/accel/accel.h"

namespace tracelab {

// Empty when the structure has no such notion (Embree's build is its own).
std::optional<bool> same_tree(const tracer::Accel& a, const tracer::Accel& b);

}  // namespace tracelab
