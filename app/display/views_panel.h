#pragma once
// The panel's Views section: named camera views (bookmarks) to go to, and
// the camera on screen saved under a name into the view file.
#include <string>

#include "app/viewer/viewer_session.h"

namespace tracelab::display {

void views_section(ViewerSession& session);

}  // namespace tracelab::display
