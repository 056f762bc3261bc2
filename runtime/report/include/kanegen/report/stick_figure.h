// kanegen report: the points of a stick figure in a time series: the column pairs
// point_<chain>_<name>_x_m, point_<chain>_<name>_y_m (horizontal, vertical position in m; chain a
// word without '_'), in column order, which is the order each chain's points are joined in.
#pragma once

#include <vector>

#include "kanegen/report/csv_columns.h"
#include "kanegen/report/document.h"

namespace kanegen::report {

// the points at the rows `rows` (indices into the time series)
std::vector<StickPoint> stick_points(const CsvColumns& timeseries, const std::vector<std::size_t>& rows);

// at most max_frames of n rows, evenly spread, the first and the last among them
std::vector<std::size_t> frame_rows(std::size_t n, std::size_t max_frames);

// the values at the rows
std::vector<double> at_rows(const std::vector<double>& values, const std::vector<std::size_t>& rows);

// values (at times t, increasing) linearly interpolated at the times x (increasing); NaN outside t
std::vector<double> interpolated(const std::vector<double>& t, const std::vector<double>& values, const std::vector<double>& x);

}  // namespace kanegen::report
