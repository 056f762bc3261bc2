// kanegen report: a document (document.h) as one HTML page that needs nothing else: the data, the
// page's script and style, uPlot and its licence inlined.
#pragma once

#include <string>

#include "kanegen/report/document.h"

namespace kanegen::report {

// throws std::runtime_error when the library was built without uPlot (tools/setup fetches it)
std::string page_html(const Json& doc);

}  // namespace kanegen::report
