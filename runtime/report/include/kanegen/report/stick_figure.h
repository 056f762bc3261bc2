// kanegen report: the points of a stick figure in a time series: the column pairs
// point_<chain>_<name>_x_m, point_<chain>_<name>_y_m (horizontal, vertical position in m; chain a
// word without '_'), in column order, which is the order each chain's points are joined in.
#pragma once

#include <vector>

#include "kanegen/report/csv_columns.h"
#include "kanegen/report/document.h"

namespace kanegen::report {

std::vector<StickPoint> stick_points(const CsvColumns& timeseries);

}  // namespace kanegen::report
