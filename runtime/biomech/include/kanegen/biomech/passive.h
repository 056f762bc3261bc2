// kanegen biomech: passive joint torques at the MTP, ankle, knee and hip (thesis §5.4.9, eqs 5.35-5.38).
#pragma once

namespace kanegen::biomech {

// Riener & Edrich (1999) passive elastic moments (ten male subjects), as published (the thesis'
// eqs 5.35-5.37 carry OCR damage; docs/biomech.md lists the corrections). Their anatomical angles in
// DEGREES: hip_flex (hip flexion +), knee_flex (knee flexion +, 0 = straight), ankle_pf (ankle
// plantar flexion +, 0 = foot perpendicular to the shank). Moments in N m, positive in the direction
// of the joint's positive angle (hip flexion, knee flexion, ankle plantar flexion).
double passive_hip_riener_edrich1999(double knee_flex_deg, double hip_flex_deg) noexcept;
double passive_knee_riener_edrich1999(double ankle_pf_deg, double knee_flex_deg, double hip_flex_deg) noexcept;
double passive_ankle_riener_edrich1999(double ankle_pf_deg, double knee_flex_deg) noexcept;

// eq 5.38 (Allen 2010): 0.000025 exp(11.5 (theta - pi)) (N m), theta (rad) the MTP angle measured on
// the side the torque resists; the torque acts to decrease theta.
double passive_mtp_allen2010(double theta_rad) noexcept;

// which MTP angle eq 5.38 reads: the inferior one (2 pi - superior) resists dorsiflexion of the toes
// (heel raise, Table 7.5 limit 80 deg); the superior one resists toe curl beyond a straight foot line.
enum class MtpPassiveSide { inferior, superior };

// passive torques on the model's joints. q and the returned torques use the model's joint coordinates
// (q22..q27 of the listing: child about parent, anticlockwise, 0 = aligned, rad); tau is the
// generalised torque conjugate to each (N m), ADDED into tau.
struct PassiveTorqueRienerEdrich1999 {
  // anterior ankle angle (between the shank and the ankle->MTP line, rad) at Riener & Edrich's 0 deg:
  // pi/2 + thetarfoot for a sole perpendicular to the shank (listing thetarfoot = 0.888189)
  double ankle_neutral_rad = 1.5707963267948966 + 0.888189;
  MtpPassiveSide mtp_side = MtpPassiveSide::inferior;
  bool include_mtp = true;
  // q (6): MTP, ankle, knee, hip, shoulder, elbow angles (rad); tau (6) (N m), accumulated
  void add_joint_torques(const double* q, double* tau) const noexcept;
};

}  // namespace kanegen::biomech
