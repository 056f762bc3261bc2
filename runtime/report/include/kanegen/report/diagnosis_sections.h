// kanegen report: the sections of a diagnosis' output folder (docs/diagnosis.md): the summary, where
// the base fit differs from the recordings (channel x phase heat map per trial), the candidates of
// each round ranked with their evidence, and the fitted and held-out trials before and after.
#pragma once

#include <string>
#include <vector>

#include "kanegen/report/document.h"

namespace kanegen::report {

// dir holds diagnosis.json
std::vector<Json> diagnosis_sections(const std::string& dir);

// a trial's residual cells (kanegen residuals' "cells": channel, phase, score_share) summed over
// bands into a channel x phase heat map, phases in the trial's "phases" order
Json where_heatmap(const std::string& trial, const Json& where_trial);

}  // namespace kanegen::report
