// libFuzzer harness for the EXR reader (tracer/image/exr_image.h): any bytes
// must give an image or an InputError. The header is screened before
// OpenEXR sees it; past that screen this fuzzes Debian's libOpenEXR itself
// (not instrumented: ASan sees its crashes and its heap through malloc, not
// every bad read inside it). Built by scripts/fuzz.sh with clang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tracer/base/error.h"
#include "tracer/image/exr_image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    tracer::decode_exr(bytes, "fuzz.exr");
  } catch (const tracer::InputError&) {
    // Refused with a message.
  }
  return 0;
}
