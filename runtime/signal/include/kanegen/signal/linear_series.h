// A sampled signal evaluated at any time: linear between samples, the first and last values held
// before and after them (a time-varying model input read from a CSV column, say).
#ifndef KANEGEN_SIGNAL_LINEAR_SERIES_H
#define KANEGEN_SIGNAL_LINEAR_SERIES_H

#include <string>
#include <vector>

#include "kanegen/signal/csv_table.h"

namespace kanegen::signal {

class LinearSeries {
 public:
  // time_s (n >= 1, strictly increasing), value (n); throws std::invalid_argument otherwise
  LinearSeries(std::vector<double> time_s, std::vector<double> value);
  // the column `column` of `table` against its time column (which must increase: else
  // std::runtime_error "file:line: ...")
  static LinearSeries from_column(const CsvTable& table, const std::string& column);

  double at(double t) const;
  double start_s() const { return time_.front(); }
  double end_s() const { return time_.back(); }

 private:
  std::vector<double> time_, value_;
};

}  // namespace kanegen::signal

#endif
