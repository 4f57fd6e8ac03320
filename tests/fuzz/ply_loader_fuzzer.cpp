// libFuzzer harness for the PLY reader (the header check, then Assimp): any
// bytes must give a scene or an InputError, never a crash, a hang, a
// sanitizer report or gigabytes (scripts/fuzz.sh sets -rss_limit_mb).
// Built by scripts/fuzz.sh with clang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tracer/base/error.h"
#include "tracer/scene/ply_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const tracer::Scene scene = tracer::parse_ply(bytes, "fuzz.ply", [](const std::string&) {});
    scene.validate();
  } catch (const tracer::InputError&) {
    // Refused with a message: what bad input should get.
  }
  return 0;
}
