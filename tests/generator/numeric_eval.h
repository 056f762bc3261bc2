// Test support: evaluate derived Equations numerically with GiNaC (no code generation), a second
// path to check the printer and the CSE against.
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "kanegen/gen/kane.h"
#include "kanegen/gen/system.h"

namespace kanegen::gen::testing {

struct NumericEquations {
  std::vector<double> M, F, G, y;
};

inline double to_double(const GiNaC::ex& e) {
  GiNaC::ex v = e.evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::runtime_error("not numeric: " + std::string(GiNaC::ex_to<GiNaC::basic>(v).class_name()));
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// q (nq), u (nu), udot (nu), r (nr), p (np)
inline NumericEquations evaluate(const System& s, const Equations& eq, double t, const std::vector<double>& q,
                                 const std::vector<double>& u, const std::vector<double>& udot,
                                 const std::vector<double>& r, const std::vector<double>& p) {
  GiNaC::exmap v;
  v[s.t] = t;
  for (size_t i = 0; i < s.q.size(); ++i) v[s.q[i]] = q[i];
  for (size_t i = 0; i < s.u.size(); ++i) v[s.u[i]] = u[i];
  for (size_t i = 0; i < s.udot.size(); ++i) v[s.udot[i]] = udot[i];
  for (size_t i = 0; i < s.r.size(); ++i) v[s.r[i]] = r[i];
  for (size_t i = 0; i < s.p.size(); ++i) v[s.p[i]] = p[i];
  for (const auto& z : eq.intermediates) v[z.sym] = z.def.subs(v).evalf();
  NumericEquations out;
  for (const auto& e : eq.mass_matrix) out.M.push_back(to_double(e.subs(v)));
  for (const auto& e : eq.forcing) out.F.push_back(to_double(e.subs(v)));
  for (const auto& e : eq.kinematics) out.G.push_back(to_double(e.subs(v)));
  for (const auto& e : eq.outputs) out.y.push_back(to_double(e.subs(v)));
  return out;
}

}  // namespace kanegen::gen::testing
