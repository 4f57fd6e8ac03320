// libFuzzer harness for the glTF reader: any bytes, as .gltf JSON or as a
// .glb container, must give a scene or an InputError, never a crash, a hang,
// a sanitizer report or gigabytes (scripts/fuzz.sh sets -rss_limit_mb). The
// file sits in an empty folder, so an external buffer URI finds nothing.
// Built by scripts/fuzz.sh with clang.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "tracer/base/error.h"
#include "tracer/scene/gltf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string folder = [] {
    char pattern[] = "/tmp/tracelab-fuzz-gltf-XXXXXX";
    const char* made = mkdtemp(pattern);
    if (!made) std::abort();
    return std::string(made);
  }();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const tracer::Scene scene =
        tracer::parse_gltf(bytes, folder + "/fuzz.gltf", [](const std::string&) {});
    scene.validate();
  } catch (const tracer::InputError&) {
    // Refused with a message: what bad input should get.
  }
  return 0;
}
