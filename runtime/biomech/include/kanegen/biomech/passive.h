// kanegen biomech: passive joint moments at the MTP, ankle, knee and hip (thesis §5.4.9, eqs 5.35-5.38),
// on anatomical angles; the scenario's joint conventions map them to model coordinates.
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

// which MTP angle eq 5.38 reads: the inferior one resists dorsiflexion of the toes (heel raise); the
// superior one resists toe curl. Both are measured from the SOLE line (MTP->heel), so that theta = pi
// with the forefoot in line with the sole (standing flat) (docs/biomech.md).
enum class MtpPassiveSide { inferior, superior };

// Riener & Edrich's three moments (N m, one leg; ankle, knee, hip, each positive in the direction
// of its angle) at anatomical angles in RADIANS: ankle plantar flexion (0 = sole perpendicular to
// the shank), knee flexion (0 = straight), hip flexion. moment (3). noexcept.
void passive_moments_riener_edrich1999(double ankle_pf_rad, double knee_flex_rad, double hip_flex_rad,
                                       double* moment) noexcept;

// eq 5.38 on the MTP angle d (rad) from the sole line (MTP->heel): 0 with the forefoot in line
// with the sole, negative when the heel rises (toes dorsiflexed). The inferior side reads
// theta = pi - d, the superior pi + d; returns the moment on d (N m): positive (inferior) or
// negative (superior), against the side's extension.
double passive_mtp_moment_allen2010(double d_rad, MtpPassiveSide side) noexcept;

}  // namespace kanegen::biomech
