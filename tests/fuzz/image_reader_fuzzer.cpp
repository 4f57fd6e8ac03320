// libFuzzer harness for the image readers (PNG and PFM, the formats compare
// and the reference cache read): any bytes must give an image or an
// InputError, and never allocate what the bytes cannot hold. The first byte
// picks the reader. Built by scripts/fuzz.sh with clang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tracer/base/error.h"
#include "tracer/image/float_image.h"
#include "tracer/image/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] & 1)
      tracer::decode_pfm(bytes, "fuzz.pfm");
    else
      tracer::decode_png(bytes, "fuzz.png");
  } catch (const tracer::InputError&) {
    // Refused with a message.
  }
  return 0;
}
