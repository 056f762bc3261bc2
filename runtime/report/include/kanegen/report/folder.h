// kanegen report: an output folder of kanegen run (summary.json, timeseries.csv), kanegen match
// (score.json, convergence.csv, a folder per trial) or kanegen diagnose (diagnosis.json) as a
// report (docs/report.md): a document, then one HTML page.
#pragma once

#include <map>
#include <string>

#include "kanegen/report/document.h"

namespace kanegen::report {

// the recordings drawn beside the simulations: a match's trial name, or "run" for a run's folder, ->
// the recording's folder; "" names a run's folder or a match's first trial
using Recordings = std::map<std::string, std::string>;

// the kind of folder from the files it holds: diagnosis.json, else score.json, else
// timeseries.csv; std::runtime_error "dir: ..." when it holds none of them, and
// "--recording NAME: ..." for a name the folder has no simulation of (a diagnosis takes none)
Json folder_document(const std::string& dir, const Recordings& recordings = {});

// folder_document as a page, written atomically to out; returns the page's size (bytes)
std::size_t write_report(const std::string& dir, const std::string& out, const Recordings& recordings = {});

}  // namespace kanegen::report
