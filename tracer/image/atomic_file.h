#pragma once
// Files a reader never sees half-written: write to path + ".partial", then
// rename over path. `write` returns false when it could not write.
#include <cstdio>
#include <filesystem>
#include <string>

#include "tracer/base/error.h"

namespace tracer {

template <typename Write>
void write_file_atomically(const std::string& path, const char* what, const Write& write) {
  const std::string temporary = path + ".partial";
  if (!write(temporary)) {
    std::remove(temporary.c_str());
    throw InputError(path + ": cannot write " + what);
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::remove(temporary.c_str());
    throw InputError(path + ": cannot write " + what + ": " + error.message());
  }
}

}  // namespace tracer
