#pragma once
// Plain values into and out of a message's bytes: the ranks are copies of
// one program, so the layout is the same on both ends (no byte swapping).
// Reading past the end throws, so a short message is an error, not garbage.
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

#include "tracer/base/error.h"

namespace tracelab {

class WireWriter {
 public:
  template <typename T>
  WireWriter& put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
    return *this;
  }
  WireWriter& put_bytes(const void* data, size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
    return *this;
  }
  WireWriter& put_text(std::string_view text) {
    put(uint64_t(text.size()));
    bytes_.append(text);
    return *this;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class WireReader {
 public:
  explicit WireReader(std::string_view bytes) : bytes_(bytes) {}
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  void get_bytes(void* out, size_t size) { std::memcpy(out, take(size), size); }
  std::string get_text() {
    const uint64_t size = get<uint64_t>();
    if (size > bytes_.size()) throw tracer::RenderError("a message shorter than its text");
    return std::string(take(size_t(size)), size_t(size));
  }

 private:
  const char* take(size_t size) {
    if (size > bytes_.size()) throw tracer::RenderError("a message shorter than its contents");
    const char* data = bytes_.data();
    bytes_.remove_prefix(size);
    return data;
  }
  std::string_view bytes_;
};

}  // namespace tracelab
