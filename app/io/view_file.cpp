#include "app/io/view_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "tracer/base/atomic_file.h"
#include "tracer/base/error.h"
#include "tracer/base/read_file.h"
#include "tracer/geometry/coordinate_range.h"

namespace tracelab {
namespace {

std::string number_text(float value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", double(value));  // 9 digits: a float's round trip
  return buffer;
}

std::string vector_text(const glm::vec3& v) {
  return number_text(v.x) + "," + number_text(v.y) + "," + number_text(v.z);
}

// The first byte that is a control character (but tab) or breaks UTF-8;
// -1 when the line is text.
int first_non_text_byte(const std::string& line) {
  for (size_t i = 0; i < line.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7f) return c;
    if (c < 0x80) continue;
    const int continuation = c >= 0xc2 && c <= 0xdf   ? 1
                             : c >= 0xe0 && c <= 0xef ? 2
                             : c >= 0xf0 && c <= 0xf4 ? 3
                                                      : -1;
    if (continuation < 0) return c;
    for (int k = 1; k <= continuation; ++k)
      if (i + size_t(k) >= line.size() ||
          (static_cast<unsigned char>(line[i + size_t(k)]) & 0xc0) != 0x80)
        return c;
    i += size_t(continuation);
  }
  return -1;
}

class LineParser {
 public:
  LineParser(const std::string& line, std::string where) : line_(line), where_(std::move(where)) {}

  // "key=" then the text up to the next space.
  std::string field(const char* key) {
    while (at_ < line_.size() && (line_[at_] == ' ' || line_[at_] == '\t')) ++at_;
    const std::string prefix = std::string(key) + "=";
    if (line_.compare(at_, prefix.size(), prefix) != 0)
      fail("expected " + prefix +
           " (a line is: eye=x,y,z target=x,y,z up=x,y,z fov=degrees "
           "name=NAME)");
    at_ += prefix.size();
    const size_t end = line_.find_first_of(" \t", at_);
    std::string value = line_.substr(at_, end == std::string::npos ? std::string::npos : end - at_);
    at_ = end == std::string::npos ? line_.size() : end;
    return value;
  }
  std::string rest(const char* key) {
    while (at_ < line_.size() && (line_[at_] == ' ' || line_[at_] == '\t')) ++at_;
    const std::string prefix = std::string(key) + "=";
    if (line_.compare(at_, prefix.size(), prefix) != 0) fail("expected " + prefix + " last");
    return line_.substr(at_ + prefix.size());
  }
  float number(const std::string& text, const char* key) {
    errno = 0;
    char* end = nullptr;
    const float value = std::strtof(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size())
      fail(std::string(key) + ": '" + text + "' is not a number");
    if (!std::isfinite(value) || errno == ERANGE)
      fail(std::string(key) + ": '" + text + "' is not a finite float");
    if (std::fabs(value) > tracer::kMaxViewCoordinate)
      fail(std::string(key) + ": " + text + " lies beyond +-4e12");
    return value;
  }
  glm::vec3 vector(const char* key) {
    const std::string text = field(key);
    glm::vec3 v(0.0f);
    size_t start = 0;
    for (int i = 0; i < 3; ++i) {
      const size_t comma = text.find(',', start);
      if ((i < 2) != (comma != std::string::npos))
        fail(std::string(key) + ": '" + text + "' is not x,y,z");
      v[i] = number(text.substr(start, i < 2 ? comma - start : std::string::npos), key);
      start = comma + 1;
    }
    return v;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw tracer::InputError(where_ + ": " + why);
  }

 private:
  const std::string& line_;
  std::string where_;
  size_t at_ = 0;
};

}  // namespace

std::span<const NamedView> builtin_views() {
  // frame_bounds of CornellBox-Water's box at 45 degrees and 1024/768, to
  // the bit (tests check it against the scene when it is present).
  static const NamedView kViews[] = {
      {"report: CornellBox-Water",
       {{-0.00795000792f, 0.795000017f, 3.00526476f},
        {-0.00795000792f, 0.795000017f, -0.0249999762f},
        {0.0f, 1.0f, 0.0f},
        45.0f}},
  };
  return kViews;
}

std::string view_name_problem(const std::string& name) {
  if (name.empty()) return "a view needs a name";
  if (name.size() > kMaxViewNameLength)
    return "the name is " + std::to_string(name.size()) + " characters; at most " +
           std::to_string(kMaxViewNameLength);
  for (unsigned char c : name)
    if (c < 0x20 || c == 0x7f) return "the name has a control character";
  if (name.front() == ' ' || name.back() == ' ') return "the name starts or ends with a space";
  for (const NamedView& view : builtin_views())
    if (view.name == name) return "'" + name + "' is a built-in view's name";
  return "";
}

std::vector<NamedView> parse_views(const std::string& text, const std::string& where) {
  std::vector<NamedView> views;
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const std::string at = where + ":" + std::to_string(number);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (const int bad = first_non_text_byte(line); bad >= 0) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", bad);
      throw tracer::InputError(at + ": not a text line (byte " + code +
                               "); a view file is UTF-8 text, one view a line");
    }
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    LineParser parser(line, at);
    NamedView view;
    view.camera.eye = parser.vector("eye");
    view.camera.target = parser.vector("target");
    view.camera.up = parser.vector("up");
    view.camera.vertical_fov_degrees = parser.number(parser.field("fov"), "fov");
    view.name = parser.rest("name");
    if (const std::string problem = view_name_problem(view.name); !problem.empty())
      parser.fail(problem);
    for (const NamedView& earlier : views)
      if (earlier.name == view.name) parser.fail("a second view named '" + view.name + "'");
    try {
      tracer::validate_camera(view.camera);
    } catch (const tracer::InputError& e) {
      parser.fail(e.what());
    }
    views.push_back(std::move(view));
  }
  return views;
}

std::string format_views(const std::vector<NamedView>& views) {
  std::string text =
      "# tracelab views (docs/view-file.md): eye, target, up, vertical fov in degrees, name\n";
  for (const NamedView& view : views)
    text += "eye=" + vector_text(view.camera.eye) + " target=" + vector_text(view.camera.target) +
            " up=" + vector_text(view.camera.up) +
            " fov=" + number_text(view.camera.vertical_fov_degrees) + " name=" + view.name + "\n";
  return text;
}

std::vector<NamedView> read_view_file(const std::string& path) {
  return parse_views(tracer::read_regular_file(path, "view file", kMaxViewFileBytes), path);
}

void write_view_file(const std::string& path, const std::vector<NamedView>& views) {
  tracer::write_file_atomically(path, format_views(views), "view file");
}

const NamedView* find_view(const std::vector<NamedView>& views, const std::string& name) {
  for (const NamedView& view : builtin_views())
    if (view.name == name) return &view;
  for (const NamedView& view : views)
    if (view.name == name) return &view;
  return nullptr;
}

}  // namespace tracelab
