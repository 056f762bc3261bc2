#include "kanegen/signal/linear_series.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace kanegen::signal {

LinearSeries::LinearSeries(std::vector<double> time_s, std::vector<double> value)
    : time_(std::move(time_s)), value_(std::move(value)) {
  if (time_.empty() || time_.size() != value_.size())
    throw std::invalid_argument("LinearSeries: needs as many values as times, at least one");
  for (std::size_t i = 1; i < time_.size(); ++i)
    if (!(time_[i] > time_[i - 1])) throw std::invalid_argument("LinearSeries: times must increase");
}

LinearSeries LinearSeries::from_column(const CsvTable& table, const std::string& column) {
  const std::vector<double>& t = table.columns.at(0);
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
    {
      std::ostringstream msg;
      msg << table.source << ":" << table.row_line[i] << ": time " << t[i] << " does not increase";
      throw std::runtime_error(msg.str());
    }
  return LinearSeries(t, table.column(column));
}

double LinearSeries::at(double t) const {
  if (!(t > time_.front())) return value_.front();
  if (!(t < time_.back())) return value_.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(time_.begin(), time_.end(), t) - time_.begin());
  const double w = (t - time_[i - 1]) / (time_[i] - time_[i - 1]);
  return value_[i - 1] + w * (value_[i] - value_[i - 1]);
}

}  // namespace kanegen::signal
