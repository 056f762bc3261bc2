// kanegen generator: the equations of motion linearised about an operating point (an equilibrium
// or a steady motion), symbolically: exact first derivatives of M, F and G through the
// intermediates, evaluated at the model's values in GiNaC's arbitrary-precision numbers.
//
// With constraints (constraints.h) the state is minimal, as in SymPy's KanesMethod.linearize (Luke
// and Peterson's method): the independent coordinates q_i and the independent speeds u_i; the
// dependent coordinates follow the configuration constraints (dq_d = P dq_i) and the dependent
// speeds are already expressions of q and u_i in the reduced equations M u_i' = F. About the
// operating point (q0, u0, r0), with u0' = M^-1 F there:
//   M du' + C du + K dq_i = H dr,   C = -d(F - M u0')/du,  K = -d(F - M u0')/dq P,  H = dF/dr
//   d/dt (dq_i, du) = A (dq_i, du) + B dr
// M, C, K are the mechanical form M q'' + C q' + K q = H r where the independent speeds are the
// independent coordinates' rates.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "kanegen/gen/kane.h"
#include "kanegen/gen/system.h"

namespace kanegen::gen {

using Matrix = std::vector<std::vector<double>>;  // rows

struct OperatingPoint {
  double t = 0;
  std::vector<double> q;  // nq (the dependent coordinates are solved from these as a first guess)
  std::vector<double> u;  // nu, the independent speeds
  std::vector<double> r;  // nr
  std::vector<double> p;  // np
};

struct Linearization {
  std::vector<std::string> q_names;   // nqi: the independent coordinates
  std::vector<std::string> u_names;   // nu
  std::vector<std::string> r_names;   // nr
  std::vector<double> q;              // nq: the operating point's coordinates, dependent ones solved
  std::vector<double> u_dependent;    // the dependent speeds there
  std::vector<double> udot;           // nu: u' there (0 at an equilibrium or a steady motion)
  Matrix A, B;                        // (nqi + nu) x (nqi + nu), (nqi + nu) x nr
  Matrix M, C, K, H;                  // nu x nu, nu x nu, nu x nqi, nu x nr
  std::vector<std::complex<double>> eigenvalues;  // of A, by real part then imaginary part
  double seconds = 0;                 // time taken
};

// throws std::runtime_error with what is wrong (a singular M, no consistent configuration)
Linearization linearize(const System& system, const Equations& equations, const OperatingPoint& at);

}  // namespace kanegen::gen
