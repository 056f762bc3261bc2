// kanegen biomech: foot-ground contact at one point (thesis §5.4.4, eqs 5.3-5.4). Ground is z = 0,
// z up, y anterior (global frame); a point below ground (z < 0) is in contact.
#pragma once

namespace kanegen::biomech {

// non-linear stiffness term of eqs 5.3/5.4 for displacement x (m): the printed x^2 is even, so it
// softens the vertical spring in compression and pushes one way only horizontally
enum class NonlinearTerm {
  x_abs_x,   // k2 x|x| (default): odd, stiffening, k2 in N m^-2 as Table 7.2
  x_squared, // k2 x^2, eqs 5.3/5.4 literally
  x_cubed,   // k2 x^3, the listing (TD_v2.al lines 685-693; k2 then in N m^-3)
};
// damping term: text -c xdot|x| (dissipative) or the listing's +c xdot|x| (vertical) / +c ydot y
enum class DampingSign { text, listing };

struct ContactVertical {   // one point's vertical parameters (toe and MTP share; heel separate)
  double k1 = 0;           // linear stiffness (N/m)
  double k2 = 0;           // non-linear stiffness (N m^-2 for x_abs_x / x_squared, N m^-3 for x_cubed)
  double c = 0;            // damping (N s m^-2: multiplies zdot |z|)
};
struct ContactHorizontal { // shared by toe, MTP and heel; the bracket of eq 5.4 multiplies R_z
  double k1 = 0;           // linear (1/m)
  double k2 = 0;           // non-linear (m^-2, or m^-3 for x_cubed)
  double c = 0;            // damping (s m^-2)
};
struct ContactOptions {
  NonlinearTerm nonlinear = NonlinearTerm::x_abs_x;
  DampingSign damping = DampingSign::text;
  // the ground cannot pull: R_z = max(R_z, 0). The text is silent; without it eq 5.3's damping term
  // pulls a point down while it rises out of the ground (Table 7.10: c_z = 3.8e6)
  bool clamp_vertical_nonnegative = true;
  // 0: the clamp is max(R_z, 0), with its switching points located as events by the driver. w > 0:
  // the C1 ramp clamp_smooth(R_z, w) instead (0 below 0, R^2 / 2w up to w, R - w/2 above; at most
  // w/2 from the exact clamp), with no events: where the clamp slides along zero (a point rising
  // out of the ground at about (k1 + k2|z|)/c) a kink in the force's slope makes BDF step in 1e-8 s.
  double clamp_smoothing_N = 0;
};

// the clamp of R_z (N) to >= 0: exact for w = 0, else the C1 ramp above
double clamp_smooth(double rz, double w) noexcept;

// a point's global state: position (m) and velocity (m/s)
struct PointState { double y = 0, z = 0, ydot = 0, zdot = 0; };

// where the horizontal spring is anchored: the y (m) at which the point first touched the ground
// (§5.4.4). `touched` false: not yet anchored (no horizontal force).
struct ContactAnchor { bool touched = false; double y0 = 0; };

struct ContactForce { double fy = 0, fz = 0; };  // ground force on the point (N), y anterior, z up

// eqs 5.3-5.4 for one point; zero while z >= 0. noexcept, no allocation.
// the vertical force of eq 5.3 before the clamp to >= 0 (N); the driver locates its zero crossings
// as events, where the clamp switches the force's slope
double vertical_force_unclamped(const ContactVertical& v, const ContactOptions& opt, const PointState& s) noexcept;

ContactForce ground_contact_mcerlain_naylor2017(const ContactVertical& v, const ContactHorizontal& h,
                                                const ContactOptions& opt, const PointState& s,
                                                const ContactAnchor& anchor) noexcept;

// anchor update for the driver, called on ACCEPTED states only (never inside the right-hand side):
// anchors at the touchdown y, interpolated linearly between the previous and the current state when
// the point crossed z = 0 between them. `reanchor` true re-anchors at every new touch (default false:
// the first touch holds for the whole contact phase, §5.4.4).
void update_contact_anchor(ContactAnchor& anchor, const PointState& previous, const PointState& current,
                           bool reanchor = false) noexcept;

}  // namespace kanegen::biomech
