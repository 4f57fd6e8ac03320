#include "app/viewer/view_bookmarks.h"

#include <filesystem>
#include <system_error>

#include "tracer/base/error.h"

namespace tracelab {

void ViewBookmarks::open(const std::string& path) {
  path_ = path;
  views_.clear();
  message_.clear();
  failed_ = false;
  readable_ = true;
  if (path_.empty()) return;
  std::error_code error;
  if (!std::filesystem::exists(path_, error) && !error) {
    message_ = path_ + ": new; saving a view creates it";
    return;
  }
  try {
    views_ = read_view_file(path_);
    message_ = path_ + ": " + std::to_string(views_.size()) + " views";
  } catch (const std::exception& e) {  // InputError, or out of memory
    message_ = std::string(e.what()) + " (not saved over: fix or move it)";
    failed_ = true;
    readable_ = false;
  }
}

std::vector<NamedView> ViewBookmarks::all() const {
  std::vector<NamedView> views(builtin_views().begin(), builtin_views().end());
  views.insert(views.end(), views_.begin(), views_.end());
  return views;
}

bool ViewBookmarks::builtin(const std::string& name) const {
  for (const NamedView& view : builtin_views())
    if (view.name == name) return true;
  return false;
}

bool ViewBookmarks::save(const std::string& name, const tracer::CameraSettings& camera) {
  if (const std::string problem = view_name_problem(name); !problem.empty()) {
    message_ = "not saved: " + problem;
    failed_ = true;
    return false;
  }
  try {
    tracer::validate_camera(camera);
  } catch (const tracer::InputError& e) {
    message_ = std::string("not saved: ") + e.what();
    failed_ = true;
    return false;
  }
  std::vector<NamedView> views = views_;
  bool replaced = false;
  for (NamedView& view : views)
    if (view.name == name) {
      view.camera = camera;
      replaced = true;
    }
  if (!replaced) views.push_back({name, camera});
  return write(views, (replaced ? "replaced '" : "saved '") + name + "'");
}

bool ViewBookmarks::remove(const std::string& name) {
  std::vector<NamedView> views;
  for (const NamedView& view : views_)
    if (view.name != name) views.push_back(view);
  if (views.size() == views_.size()) {
    message_ = "no view '" + name + "' in the file";
    failed_ = true;
    return false;
  }
  return write(views, "deleted '" + name + "'");
}

bool ViewBookmarks::write(const std::vector<NamedView>& views, const std::string& done) {
  failed_ = true;
  if (path_.empty()) {
    message_ = "not saved: no view file (tracelab view --view-file FILE)";
    return false;
  }
  if (!readable_) {
    message_ = "not saved: " + path_ + " could not be read; fix or move it first";
    return false;
  }
  try {
    write_view_file(path_, views);
  } catch (const std::exception& e) {  // OutputError, or out of memory: a message, never a crash
    message_ = std::string("not saved: ") + e.what();
    return false;
  }
  views_ = views;
  message_ = done + " in " + path_;
  failed_ = false;
  return true;
}

}  // namespace tracelab
