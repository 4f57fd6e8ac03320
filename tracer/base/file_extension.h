#pragma once
#include <string>

namespace tracer {

// The file name's text from its last dot, lower case (".exr" for
// "Frame.EXR", ".obj" for ".obj"); empty when the name has no dot. What
// picks a reader or a writer by the name, so every one picks alike.
std::string lowercase_extension(const std::string& path);

}  // namespace tracer
