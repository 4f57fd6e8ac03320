#pragma once
// The panel's "Results" section: the results table's rows of the view on
// screen (results_table.h) and "export CSV", which writes every row.
#include "app/viewer/viewer_session.h"

namespace tracelab::display {

// Inside the panel's window, under its "Results" header.
void results_section(const ViewerSession& session);

}  // namespace tracelab::display
