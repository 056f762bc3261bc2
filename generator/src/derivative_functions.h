// GiNaC functions the derivatives are written with: |x| whose derivative is sign(x) (GiNaC's own
// abs'(x) = x/|x| is 0/0 at x = 0), and sign(x) whose derivative is 0. The emitted code prints
// them as std::fabs and kg_sign.
#pragma once

#include <ginac/ginac.h>

namespace kanegen::gen {

DECLARE_FUNCTION_1P(kg_abs)
DECLARE_FUNCTION_1P(kg_sign)

// e with every abs(x) as kg_abs(x)
GiNaC::ex with_differentiable_abs(const GiNaC::ex& e);

}  // namespace kanegen::gen
