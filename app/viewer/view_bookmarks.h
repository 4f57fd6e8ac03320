#pragma once
// The viewer's named views: the built-in ones and those of a view file
// (app/io/view_file.h) that `tracelab view --view-file FILE` names. Saving
// or deleting writes the whole file again, atomically. A file that cannot be
// read or written leaves a message for the panel, never an exception.
#include <string>
#include <vector>

#include "app/io/view_file.h"

namespace tracelab {

class ViewBookmarks {
 public:
  // The file's views, read now; path empty: no file (saving says so).
  // A missing file is a new, empty one, written on the first save.
  void open(const std::string& path);
  const std::string& path() const { return path_; }
  // Built-ins first, then the file's, in its order.
  std::vector<NamedView> all() const;
  bool builtin(const std::string& name) const;
  // Adds the view, or replaces the one of that name; false, with a message,
  // for a bad name or a file that cannot be written (the list is unchanged).
  bool save(const std::string& name, const tracer::CameraSettings& camera);
  bool remove(const std::string& name);
  // What the last open, save or delete did, or why it failed.
  const std::string& message() const { return message_; }
  bool failed() const { return failed_; }

 private:
  bool write(const std::vector<NamedView>& views, const std::string& done);

  std::string path_;
  std::vector<NamedView> views_;  // the file's
  std::string message_;
  bool failed_ = false;
  bool readable_ = true;  // false: the file could not be read, so saving would lose its views
};

}  // namespace tracelab
