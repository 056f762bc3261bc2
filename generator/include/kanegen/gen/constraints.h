// kanegen generator: constraints held by dependent speeds (SymPy's KanesMethod with u_dependent,
// velocity_constraints and configuration_constraints).
//
// Kane's method (kane.h) derives M u' = F with every speed independent and the constraints as rows:
// configuration constraints f(q, t) = 0 and velocity constraints B(q, t) u + b(q, t) = 0 (the
// configuration constraints' rates among them). The reduction solves the velocity constraints for
// the dependent speeds, u_d = A u_i + c, so that u = C u_i + (0, c) with C = [I; A], and projects:
//   C^T M C u_i' = C^T (F - M a),   a = (0, a_d), a_d the part of u_d' without u_i',
// Kane's equations in the independent speeds; the constraint forces do no work along C and drop
// out. The dependent speeds become intermediates (expressions of q, u_i), and so q' = G(q, u) stays.
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "kanegen/gen/kane.h"
#include "kanegen/gen/system.h"

namespace kanegen::gen {

// a disc's contact with the plane: the contact point P = C + r e (e the unit vector in the disc's
// plane towards the ground) and the velocity of the disc's material point at P, v_C + w x (r e);
// newtonian components
struct RollingContact {
  Vec3 position, velocity;
};
// R (3x3): the disc's frame in newtonian components; w: its angular velocity in its own frame;
// r_centre, v_centre: the centre's position and velocity, newtonian
RollingContact rolling_contact(const Constraint& c, const Mat3& R, const Vec3& w, const Vec3& r_centre,
                               const Vec3& v_centre);

// M, F in the independent speeds (above); system.u, u_names, udot, u_initial keep the independent
// speeds only (the dependent ones move to u_dependent), and system.q_initial satisfies the
// configuration constraints. The elimination's pivots are chosen at the model's initial state
// (where that state is singular, at a fixed pseudo-random one): where a chosen pivot vanishes
// the dependent speeds are not solvable that way (a singular configuration). No constraints: nothing changes. Throws ModelError when the initial state has
// no solution.
void reduce_to_independent_speeds(System& system, Equations& equations);

// q (nq) with the dependent coordinates solved from the configuration constraints by Newton's
// method at the working precision (GiNaC::Digits), the others as given; t, p (np) as given.
// Throws std::runtime_error when it does not converge.
std::vector<GiNaC::numeric> solve_configuration(const System& system, const Equations& equations,
                                                std::vector<GiNaC::numeric> q, const GiNaC::numeric& t,
                                                const std::vector<GiNaC::numeric>& p);

}  // namespace kanegen::gen
