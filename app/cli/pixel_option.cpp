#include "app/cli/pixel_option.h"

#include <charconv>

#include "tracer/base/error.h"

namespace tracelab {
namespace {

// What the user typed, fit for one line of an error message.
std::string printable(const std::string& text) {
  std::string out;
  for (char c : text.substr(0, 40)) out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
  return text.size() > 40 ? out + "..." : out;
}

}  // namespace

std::pair<int, int> parse_pixel(const std::string& text, const char* flag) {
  const auto bad = [&] {
    return tracer::InputError(std::string(flag) + " '" + printable(text) +
                              "': expected two integers X,Y, the column and row from the "
                              "image's top-left corner (e.g. " +
                              flag + " 512,400)");
  };
  const size_t comma = text.find(',');
  if (comma == std::string::npos) throw bad();
  const std::string parts[2] = {text.substr(0, comma), text.substr(comma + 1)};
  int values[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const char* first = parts[i].data();
    const char* last = first + parts[i].size();
    const auto [end, error] = std::from_chars(first, last, values[i]);
    if (parts[i].empty() || error != std::errc() || end != last) throw bad();
  }
  return {values[0], values[1]};
}

}  // namespace tracelab
