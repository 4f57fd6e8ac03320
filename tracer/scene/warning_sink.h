#pragma once
// How a scene reader reports a problem it tolerates (a missing MTL, an
// unknown material, a glTF feature tracelab ignores): one call per problem.
#include <functional>
#include <string>

namespace tracer {

using WarningSink = std::function<void(const std::string&)>;

}  // namespace tracer
