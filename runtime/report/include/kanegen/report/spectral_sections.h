// kanegen report: spectra in an output folder: every CSV file whose first column is frequency_hz
// (kanegen spectral's PSDs and transfer functions), plotted against frequency, and every band
// summary (kanegen spectral --summary) as a table.
#pragma once

#include <string>
#include <vector>

#include "kanegen/report/document.h"

namespace kanegen::report {

// one section with a plot per such file and a table per band summary in dir (not its
// subfolders), in name order; none without
std::vector<Json> spectral_sections(const std::string& dir, const std::string& id_prefix);

}  // namespace kanegen::report
