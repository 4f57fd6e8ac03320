#pragma once
// The panel's Lights section: the point lights in use and where they came
// from (the command line, the scene's default, the panel), each one's
// position and intensity, add, remove, and a headlight at the eye.
#include "app/viewer/viewer_session.h"

namespace tracelab::display {

// "Lights: 1, default###Lights": what a closed header still tells.
std::string lights_header(const ViewerSession& session);
void lights_section(ViewerSession& session);

}  // namespace tracelab::display
