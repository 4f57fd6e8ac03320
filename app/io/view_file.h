#pragma once
// Named camera views (bookmarks) in a small text file, one view a line
// (docs/view-file.md):
//   # tracelab views
//   eye=-0.008,0.795,3.005 target=-0.008,0.795,-0.025 up=0,1,0 fov=45 name=front
// Blank lines and lines starting with '#' are ignored; the name is the rest of
// its line. Written whole and atomically (tracer/base/atomic_file.h), read as
// hostile input: any fault is one InputError naming the file and the line.
#include <span>
#include <string>
#include <vector>

#include "tracer/geometry/camera.h"

namespace tracelab {

struct NamedView {
  std::string name;
  tracer::CameraSettings camera;
  bool operator==(const NamedView&) const = default;
};

inline constexpr size_t kMaxViewFileBytes = size_t(1) << 20;
inline constexpr size_t kMaxViewNameLength = 80;

// The views every list has, whatever the file: "report: CornellBox-Water",
// the camera of the report's 1024x768 renders (the automatic camera of
// CornellBox-Water at that size, tracer::frame_bounds).
std::span<const NamedView> builtin_views();

// Empty when `name` is a name a view may have (1 to kMaxViewNameLength
// printable characters, no leading or trailing space, not a built-in's);
// otherwise why not.
std::string view_name_problem(const std::string& name);

// `where` names the text in messages (the file's path).
std::vector<NamedView> parse_views(const std::string& text, const std::string& where);
std::string format_views(const std::vector<NamedView>& views);
// A regular file (read_regular_file's checks) parsed.
std::vector<NamedView> read_view_file(const std::string& path);
// Throws OutputError when the file cannot be written.
void write_view_file(const std::string& path, const std::vector<NamedView>& views);

// The built-in or listed view of that name; nullptr when there is none.
const NamedView* find_view(const std::vector<NamedView>& views, const std::string& name);

}  // namespace tracelab
