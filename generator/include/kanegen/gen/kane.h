// kanegen generator: System -> Equations by Kane's method (stage 2b).
//
//   M(q, p) u' = F(t, q, u, r, p),   q' = G(q, u, t, p),   y = Y(t, q, u, u', r, p)
//
// Kinematics is recursive (each frame from its parent, each point from its base) and every
// non-trivial quantity is named by an intermediate symbol (Autolev's "autoz"), so expressions stay
// small and are never expanded. M is built from partial velocities directly:
//   M_rs = sum_B m v_r.v_s + w_r.I.w_s,   F_r = F_r(active) - sum_B (m a0.v_r + (I a0_w + w x I w).w_r)
// with a0 the velocity-only part of the acceleration.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "kanegen/gen/system.h"

namespace kanegen::gen {

// z = def, where def uses q, u, t, p, r and earlier intermediates only
struct Intermediate {
  GiNaC::realsymbol sym;
  GiNaC::ex def;
};

struct Equations {
  std::vector<Intermediate> intermediates;  // dependency order
  std::vector<GiNaC::ex> mass_matrix;       // nu*nu, row-major (symmetric)
  std::vector<GiNaC::ex> forcing;           // nu
  std::vector<GiNaC::ex> kinematics;        // nq: G
  std::vector<GiNaC::ex> outputs;           // ny
  // constraints (constraints.h), each held at 0: configuration constraints of (q, t, p), one per
  // dependent coordinate, and velocity constraints linear in u, one per dependent speed (the
  // configuration constraints' rates among them)
  std::vector<GiNaC::ex> configuration_constraints;  // n_config
  std::vector<GiNaC::ex> velocity_constraints;       // n_dependent
  std::vector<int> dependent_coordinates;            // n_config: indices into System::q
  std::vector<int> dependent_speeds;                 // n_dependent: indices into System::u before the reduction
};

// Kane's method with every speed independent (q' linear in u, which build_system has checked);
// a system's constraints come out as rows in Equations, for reduce_to_independent_speeds
// (constraints.h)
Equations kanes_method(const System& system);

}  // namespace kanegen::gen
