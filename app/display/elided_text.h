#pragma once
// One line of text that never wraps and never grows the panel: too long for
// the space left, its middle gives way to "..." (a path keeps its start and
// its file name), and hovering it shows the whole text. Lines that come and
// go (a report, a saved file) keep their place so nothing below them moves.
#include <imgui.h>

#include <string>

namespace tracelab::display {

void elided_text(const std::string& text, const ImVec4& colour);

}  // namespace tracelab::display
