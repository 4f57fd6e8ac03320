// libFuzzer harness for the OBJ + MTL loader: any bytes must give a scene or
// an InputError, never a crash, a hang or a sanitizer report. The input is an
// OBJ file, optionally followed by "\n#MTL\n" and an MTL file, which the OBJ
// can name with `mtllib fuzz.mtl`. Built by scripts/fuzz.sh with clang.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tracer/base/error.h"
#include "tracer/scene/obj_loader.h"

namespace {

const std::string& folder() {
  static const std::string dir = [] {
    char pattern[] = "/tmp/tracelab-fuzz-XXXXXX";
    const char* made = mkdtemp(pattern);
    if (!made) std::abort();
    return std::string(made);
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string separator = "\n#MTL\n";
  const size_t split = input.find(separator);
  const std::string obj = input.substr(0, split);
  const std::string mtl_path = folder() + "/fuzz.mtl";
  if (split != std::string::npos) {
    FILE* file = std::fopen(mtl_path.c_str(), "wb");
    if (!file) std::abort();
    const std::string mtl = input.substr(split + separator.size());
    std::fwrite(mtl.data(), 1, mtl.size(), file);
    std::fclose(file);
  } else {
    ::unlink(mtl_path.c_str());
  }
  try {
    const tracer::Scene scene =
        tracer::parse_obj(obj, folder() + "/fuzz.obj", [](const std::string&) {});
    scene.validate();
  } catch (const tracer::InputError&) {
    // Refused with a message: what bad input should get.
  }
  return 0;
}
