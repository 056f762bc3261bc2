// kanegen biomech: foot-ground contact (thesis §5.4.4, eqs 5.3-5.4)
#include "kanegen/biomech/contact.h"

#include <cmath>

namespace kanegen::biomech {

namespace {
double nonlinear(NonlinearTerm t, double x) {
  switch (t) {
    case NonlinearTerm::x_abs_x: return x * std::fabs(x);
    case NonlinearTerm::x_squared: return x * x;
    case NonlinearTerm::x_cubed: return x * x * x;
  }
  return 0.0;
}
}  // namespace

double vertical_force_unclamped(const ContactVertical& v, const ContactOptions& opt, const PointState& s) noexcept {
  // eq 5.3
  const double z = s.z;
  const double damp = opt.damping == DampingSign::text ? -v.c * s.zdot * std::fabs(z) : v.c * s.zdot * std::fabs(z);
  return -(v.k1 * z + v.k2 * nonlinear(opt.nonlinear, z)) + damp;
}

double clamp_smooth(double rz, double w) noexcept {
  if (rz <= 0) return 0.0;
  if (w <= 0 || rz >= w) return w > 0 ? rz - 0.5 * w : rz;
  return rz * rz / (2 * w);
}

ContactForce ground_contact_mcerlain_naylor2017(const ContactVertical& v, const ContactHorizontal& h,
                                                const ContactOptions& opt, const PointState& s,
                                                const ContactAnchor& anchor) noexcept {
  ContactForce f;
  // no force while the point is at or above the ground (§5.4.4)
  if (s.z >= 0) return f;
  double rz = vertical_force_unclamped(v, opt, s);
  if (opt.clamp_vertical_nonnegative) rz = clamp_smooth(rz, opt.clamp_smoothing_N);
  f.fz = rz;
  // horizontal force, eq 5.4: spring about the touchdown anchor, scaled by R_z
  if (anchor.touched) {
    const double y = s.y - anchor.y0;
    const double hd = opt.damping == DampingSign::text ? -h.c * s.ydot * std::fabs(y) : h.c * s.ydot * y;
    f.fy = (-(h.k1 * y + h.k2 * nonlinear(opt.nonlinear, y)) + hd) * rz;
  }
  return f;
}

void update_contact_anchor(ContactAnchor& anchor, const PointState& previous, const PointState& current,
                           bool reanchor) noexcept {
  // leaving the ground releases the anchor only when re-anchoring is asked for
  if (current.z >= 0) {
    if (reanchor) anchor.touched = false;
    return;
  }
  if (anchor.touched) return;
  // first accepted state below ground: anchor where the path crossed z = 0
  double y0 = current.y;
  if (previous.z >= 0 && previous.z != current.z) {
    const double w = previous.z / (previous.z - current.z);
    y0 = previous.y + w * (current.y - previous.y);
  }
  anchor.touched = true;
  anchor.y0 = y0;
}

}  // namespace kanegen::biomech
