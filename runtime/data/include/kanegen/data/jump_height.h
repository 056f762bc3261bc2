// Jump height two ways (thesis §7.3.1 uses the take-off velocity of the mass centre with the
// constant-acceleration equations): from the vertical take-off velocity, h = v^2 / 2g, and from
// the flight time, h = g T^2 / 8 (take-off and landing at the same mass-centre height). The
// take-off velocity comes from the impulse of the vertical ground reaction force; the touchdown
// velocity it starts from, from marker heights before touchdown (constant acceleration).
#ifndef KANEGEN_DATA_JUMP_HEIGHT_H
#define KANEGEN_DATA_JUMP_HEIGHT_H

#include <cstddef>
#include <vector>

namespace kanegen::data {

inline constexpr double kGravity = 9.81;  // m/s^2, as in the drop-jump model

// g T^2 / 8 (m) for flight time T (s)
double jump_height_from_flight_time(double flight_time_s, double g = kGravity);

// v^2 / 2g (m) for an upward take-off velocity v (m/s); 0 for v <= 0
double jump_height_from_takeoff_velocity(double takeoff_velocity_m_s, double g = kGravity);

// vertical velocity (m/s) at t[last] from the velocity v_first at t[first] and the impulse of the
// vertical force fz (N) between them (trapezoidal rule): v_first + (integral fz dt) / m - g dt.
// t, fz: (n) samples; first < last < n; mass_kg > 0. Throws std::invalid_argument otherwise.
double velocity_from_impulse(const std::vector<double>& t, const std::vector<double>& fz, std::size_t first,
                             std::size_t last, double mass_kg, double v_first_m_s, double g = kGravity);

// the thesis' touchdown velocity: falling from rest at the greatest height h_max to height h
// (m): -sqrt(2 g (h_max - h)) (m/s); 0 when h >= h_max
double fall_velocity(double h_max_m, double h_m, double g = kGravity);

// vertical velocity (m/s) at t[last] of heights h (n, m) in free flight over samples
// [first, last]: least-squares fit of h = a + v (t - t[last]) - g (t - t[last])^2 / 2 with g
// fixed. Needs last >= first + 2, no NaN there; throws std::invalid_argument otherwise.
double flight_velocity_fit(const std::vector<double>& t, const std::vector<double>& h, std::size_t first,
                           std::size_t last, double g = kGravity);

}  // namespace kanegen::data

#endif
