#include "kanegen/data/jump_height.h"

#include <cmath>
#include <stdexcept>

namespace kanegen::data {

double jump_height_from_flight_time(double flight_time_s, double g) { return g * flight_time_s * flight_time_s / 8.0; }

double jump_height_from_takeoff_velocity(double takeoff_velocity_m_s, double g) {
  return takeoff_velocity_m_s > 0 ? takeoff_velocity_m_s * takeoff_velocity_m_s / (2.0 * g) : 0.0;
}

double velocity_from_impulse(const std::vector<double>& t, const std::vector<double>& fz, std::size_t first,
                             std::size_t last, double mass_kg, double v_first_m_s, double g) {
  if (t.size() != fz.size() || !(first < last) || last >= t.size() || !(mass_kg > 0))
    throw std::invalid_argument("velocity_from_impulse: needs first < last < n, equal lengths and mass > 0");
  double impulse = 0;
  for (std::size_t i = first; i < last; ++i) impulse += 0.5 * (fz[i] + fz[i + 1]) * (t[i + 1] - t[i]);
  return v_first_m_s + impulse / mass_kg - g * (t[last] - t[first]);
}

double fall_velocity(double h_max_m, double h_m, double g) {
  return h_m >= h_max_m ? 0.0 : -std::sqrt(2.0 * g * (h_max_m - h_m));
}

double flight_velocity_fit(const std::vector<double>& t, const std::vector<double>& h, std::size_t first,
                           std::size_t last, double g) {
  if (t.size() != h.size() || last >= t.size() || last < first + 2)
    throw std::invalid_argument("flight_velocity_fit: needs first + 2 <= last < n and equal lengths");
  // h + g s^2 / 2 = a + v s, s = t - t[last]: a straight-line fit
  double ss = 0, sy = 0, sss = 0, ssy = 0;
  const double n = static_cast<double>(last - first + 1);
  for (std::size_t i = first; i <= last; ++i) {
    if (std::isnan(h[i])) throw std::invalid_argument("flight_velocity_fit: missing height in the window");
    const double s = t[i] - t[last], y = h[i] + 0.5 * g * s * s;
    ss += s, sy += y, sss += s * s, ssy += s * y;
  }
  return (n * ssy - ss * sy) / (n * sss - ss * ss);
}

}  // namespace kanegen::data
