#include "derivative_functions.h"

namespace kanegen::gen {
namespace {

GiNaC::ex kg_abs_eval(const GiNaC::ex& x) {
  if (GiNaC::is_a<GiNaC::numeric>(x)) return GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(x));
  return kg_abs(x).hold();
}
GiNaC::ex kg_abs_derivative(const GiNaC::ex& x, unsigned) { return kg_sign(x); }

GiNaC::ex kg_sign_eval(const GiNaC::ex& x) {
  if (GiNaC::is_a<GiNaC::numeric>(x)) return GiNaC::ex_to<GiNaC::numeric>(x).csgn();
  return kg_sign(x).hold();
}
GiNaC::ex kg_sign_derivative(const GiNaC::ex&, unsigned) { return 0; }

}  // namespace

REGISTER_FUNCTION(kg_abs, eval_func(kg_abs_eval).derivative_func(kg_abs_derivative))
REGISTER_FUNCTION(kg_sign, eval_func(kg_sign_eval).derivative_func(kg_sign_derivative))

GiNaC::ex with_differentiable_abs(const GiNaC::ex& e) {
  const GiNaC::ex pattern = GiNaC::abs(GiNaC::wild(0));
  if (!e.has(pattern)) return e;
  return e.subs(pattern == kg_abs(GiNaC::wild(0)));
}

}  // namespace kanegen::gen
