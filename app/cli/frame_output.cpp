#include "app/cli/frame_output.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace tracelab {
namespace {

std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

}  // namespace

void write_frame(const tracer::FloatImage& linear, const tracer::Image& encoded,
                 const std::string& path) {
  if (lower_extension(path) == ".pfm")
    tracer::write_pfm(linear, path);
  else
    tracer::write_png(encoded, path);
}

}  // namespace tracelab
