#include "kanegen/data/gap_fill.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace kanegen::data {

namespace {

// the runs of NaN in v
std::vector<Gap> find_gaps(const std::vector<double>& v) {
  std::vector<Gap> gaps;
  for (std::size_t i = 0; i < v.size();) {
    if (!std::isnan(v[i])) {
      ++i;
      continue;
    }
    Gap g{i, 0, false, i == 0};
    while (i < v.size() && std::isnan(v[i])) ++i, ++g.length;
    g.at_edge = g.at_edge || i == v.size();
    gaps.push_back(g);
  }
  return gaps;
}

// Lagrange polynomial through (xs[k], ys[k]) evaluated at x
double lagrange(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  double sum = 0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    double term = ys[k];
    for (std::size_t j = 0; j < xs.size(); ++j)
      if (j != k) term *= (x - xs[j]) / (xs[k] - xs[j]);
    sum += term;
  }
  return sum;
}

// interpolates the samples of gap g from its neighbours (the gap is inside the record)
void fill_one(std::vector<double>& v, const Gap& g, GapInterpolation method) {
  const std::size_t before = g.first - 1, after = g.first + g.length;
  std::vector<double> xs{static_cast<double>(before), static_cast<double>(after)};
  std::vector<double> ys{v[before], v[after]};
  const bool cubic = method == GapInterpolation::cubic && before >= 1 && after + 1 < v.size() &&
                     !std::isnan(v[before - 1]) && !std::isnan(v[after + 1]);
  if (cubic) {
    xs = {static_cast<double>(before - 1), xs[0], xs[1], static_cast<double>(after + 1)};
    ys = {v[before - 1], ys[0], ys[1], v[after + 1]};
  }
  for (std::size_t i = g.first; i < after; ++i) v[i] = lagrange(xs, ys, static_cast<double>(i));
}

}  // namespace

std::vector<Gap> fill_gaps(std::vector<double>& v, std::size_t max_gap, GapInterpolation method) {
  auto gaps = find_gaps(v);
  for (auto& g : gaps) {
    g.filled = !g.at_edge && g.length <= max_gap;
    if (g.filled) fill_one(v, g, method);
  }
  return gaps;
}

std::string to_string(GapInterpolation method) { return method == GapInterpolation::cubic ? "cubic" : "linear"; }

GapInterpolation gap_interpolation_from(const std::string& text) {
  if (text == "cubic") return GapInterpolation::cubic;
  if (text == "linear") return GapInterpolation::linear;
  throw std::invalid_argument("gap interpolation '" + text + "' is not 'cubic' or 'linear'");
}

std::string describe_gaps(const std::vector<Gap>& gaps, std::size_t max_gap, GapInterpolation method) {
  std::size_t filled = 0;
  std::string open;
  for (const auto& g : gaps) {
    if (g.filled) ++filled;
    else open += fmt::format("{}{} samples from index {}{}", open.empty() ? "" : ", ", g.length, g.first, g.at_edge ? " (at an end)" : "");
  }
  std::string s = fmt::format("gap fill ({}, <= {} samples): {} filled", to_string(method), max_gap, filled);
  if (!open.empty()) s += "; not filled: " + open;
  return s;
}

}  // namespace kanegen::data
