// kanegen generator: numeric values and first derivatives of expressions written with Equations'
// intermediates, at one point (forward mode), in GiNaC's arbitrary-precision numbers at the
// working precision (GiNaC::Digits): exact derivatives evaluated with enough digits that the
// 14 printed digits of a published table can be compared.
#pragma once

#include <map>
#include <vector>

#include <ginac/ginac.h>

#include "kanegen/gen/kane.h"

namespace kanegen::gen {

// a value and its derivatives by each variable
struct Dual {
  GiNaC::numeric v;
  std::vector<GiNaC::numeric> d;  // nvar
};

class DualEvaluator {
 public:
  // leaves: the value of every symbol that is not an intermediate (q, u, t, r, p, ...);
  // variables: the symbols the derivatives are taken by (leaves)
  DualEvaluator(const Equations& eq, const std::map<GiNaC::ex, GiNaC::numeric, GiNaC::ex_is_less>& leaves,
                const std::vector<GiNaC::ex>& variables);
  // throws std::runtime_error for a symbol without a value or a function it does not know
  Dual operator()(const GiNaC::ex& e);
  size_t nvar() const { return nvar_; }

 private:
  Dual constant(const GiNaC::numeric& v) const { return {v, std::vector<GiNaC::numeric>(nvar_, 0)}; }
  Dual of_symbol(const GiNaC::ex& s);
  Dual of_function(const GiNaC::ex& e);
  Dual of_power(const GiNaC::ex& e);
  size_t nvar_;
  std::map<GiNaC::ex, const GiNaC::ex*, GiNaC::ex_is_less> definitions_;
  std::map<GiNaC::ex, Dual, GiNaC::ex_is_less> memo_;
};

// a number given as a double at the working precision (its binary value exactly, then rounded)
GiNaC::numeric working_number(double x);

}  // namespace kanegen::gen
