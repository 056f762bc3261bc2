// kanegen generator: Equations -> their first derivatives (stage 2c), for the implicit
// integrator's Jacobian.
//
// With R(q, u, u', r) = F(t, q, u, r, p) - M(q, p) u', the Jacobian of u' = M^-1 F is
//   du'/dq = M^-1 dR/dq (at u' = M^-1 F),   du'/du = M^-1 dF/du,   du'/dr = M^-1 dF/dr,
// so one factorisation of M gives all of it. Derivatives are taken through the intermediates by
// the chain rule in forward mode (dz/dx = d def/dx + sum_i d def/dz_i dz_i/dx, for the x each z
// depends on), each non-trivial one a new intermediate, so that nothing is expanded.
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "kanegen/gen/kane.h"
#include "kanegen/gen/system.h"

namespace kanegen::gen {

struct EquationDerivatives {
  std::vector<Intermediate> intermediates;  // the derivatives of Equations::intermediates, dependency order
  // row-major; u' as the <speed>_dot symbols (System::udot)
  std::vector<GiNaC::ex> residual_q;  // dR/dq (nu*nq), R = F - M u'
  std::vector<GiNaC::ex> forcing_u;   // dF/du (nu*nu)
  std::vector<GiNaC::ex> forcing_r;   // dF/dr (nu*nr)
  std::vector<GiNaC::ex> kinematics_q, kinematics_u;  // dG/dq (nq*nq), dG/du (nq*nu)
  // per output group (System::output_groups): dy/dq (n*nq), dy/du (n*nu); empty when an output of
  // the group reads u' or r
  struct Group {
    std::vector<GiNaC::ex> q, u;
  };
  std::vector<Group> groups;
};

EquationDerivatives differentiate(const System& system, const Equations& equations);

}  // namespace kanegen::gen
