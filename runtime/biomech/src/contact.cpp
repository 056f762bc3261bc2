// kanegen biomech: foot-ground contact (thesis §5.4.4, eqs 5.3-5.4)
#include "kanegen/biomech/contact.h"

#include <cmath>

#include "laws.h"

namespace kanegen::biomech {

double vertical_force_unclamped(const ContactVertical& v, const ContactOptions& opt, const PointState& s) noexcept {
  return laws::vertical_force_unclamped(v, opt, s.z, s.zdot);
}

double clamp_smooth(double rz, double w) noexcept { return laws::clamp_smooth(rz, w); }

ContactForce ground_contact_mcerlain_naylor2017(const ContactVertical& v, const ContactHorizontal& h,
                                                const ContactOptions& opt, const PointState& s,
                                                const ContactAnchor& anchor) noexcept {
  ContactForce f;
  laws::ground_contact(v, h, opt, s.y, s.z, s.ydot, s.zdot, anchor, f.fy, f.fz);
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
