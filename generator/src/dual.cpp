// Forward-mode evaluation over GiNaC expression trees.
#include "dual.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace kanegen::gen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// f(a) with its derivative f'(a) applied to a's derivatives
Dual chain(const Dual& a, const numeric& value, const numeric& slope) {
  Dual out{value, a.d};
  for (auto& x : out.d) x = x * slope;
  return out;
}

numeric as_float(const numeric& x) { return GiNaC::ex_to<numeric>(ex(x).evalf()); }

std::string text(const ex& e) {
  std::ostringstream o;
  o << e;
  return o.str();
}

}  // namespace

numeric working_number(double x) {
  int e = 0;
  double m = std::frexp(x, &e);
  // 53 bits of mantissa as an integer, times 2^(e - 53): exact
  numeric mant(static_cast<long>(std::ldexp(m, 53)));
  numeric scale = numeric(2).power(numeric(e - 53));
  return as_float(mant * scale);
}

DualEvaluator::DualEvaluator(const Equations& eq, const std::map<ex, numeric, GiNaC::ex_is_less>& leaves,
                             const std::vector<ex>& variables)
    : nvar_(variables.size()) {
  for (const auto& z : eq.intermediates) definitions_[z.sym] = &z.def;
  for (const auto& [s, v] : leaves) memo_[s] = constant(v);
  for (size_t i = 0; i < variables.size(); ++i) {
    auto it = memo_.find(variables[i]);
    if (it == memo_.end()) throw std::runtime_error(fmt::format("no value for the variable '{}'", text(variables[i])));
    it->second.d[i] = 1;
  }
}

Dual DualEvaluator::operator()(const ex& e) {
  if (GiNaC::is_a<numeric>(e)) return constant(GiNaC::ex_to<numeric>(e));
  if (GiNaC::is_a<GiNaC::symbol>(e)) return of_symbol(e);
  if (GiNaC::is_a<GiNaC::constant>(e)) return constant(GiNaC::ex_to<numeric>(e.evalf()));
  if (GiNaC::is_a<GiNaC::add>(e)) {
    Dual sum = constant(0);
    for (size_t i = 0; i < e.nops(); ++i) {
      Dual t = (*this)(e.op(i));
      sum.v += t.v;
      for (size_t k = 0; k < nvar_; ++k) sum.d[k] += t.d[k];
    }
    return sum;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    Dual prod = constant(1);
    for (size_t i = 0; i < e.nops(); ++i) {
      Dual t = (*this)(e.op(i));
      for (size_t k = 0; k < nvar_; ++k) prod.d[k] = prod.d[k] * t.v + prod.v * t.d[k];
      prod.v *= t.v;
    }
    return prod;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return of_power(e);
  if (GiNaC::is_a<GiNaC::function>(e)) return of_function(e);
  throw std::runtime_error(fmt::format("cannot evaluate '{}' numerically", text(e)));
}

Dual DualEvaluator::of_symbol(const ex& s) {
  auto m = memo_.find(s);
  if (m != memo_.end()) return m->second;
  auto d = definitions_.find(s);
  if (d == definitions_.end()) throw std::runtime_error(fmt::format("no value for the symbol '{}'", text(s)));
  Dual v = (*this)(*d->second);
  memo_.emplace(s, v);
  return v;
}

Dual DualEvaluator::of_power(const ex& e) {
  Dual b = (*this)(e.op(0));
  if (GiNaC::is_a<numeric>(e.op(1))) {
    numeric x = GiNaC::ex_to<numeric>(e.op(1));
    numeric base = x.is_integer() ? b.v : as_float(b.v);
    return chain(b, base.power(x), x * base.power(x - 1));
  }
  // b^x = exp(x log b)
  Dual x = (*this)(e.op(1));
  numeric lb = GiNaC::log(as_float(b.v)), value = GiNaC::exp(x.v * lb);
  Dual out{value, std::vector<numeric>(nvar_)};
  for (size_t k = 0; k < nvar_; ++k) out.d[k] = value * (x.d[k] * lb + x.v * b.d[k] / b.v);
  return out;
}

Dual DualEvaluator::of_function(const ex& e) {
  const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
  if (name == "atan2") {  // GiNaC's atan2(y, x)
    Dual y = (*this)(e.op(0)), x = (*this)(e.op(1));
    numeric r2 = x.v * x.v + y.v * y.v;
    Dual out{GiNaC::atan(as_float(y.v), as_float(x.v)), std::vector<numeric>(nvar_)};
    for (size_t k = 0; k < nvar_; ++k) out.d[k] = (x.v * y.d[k] - y.v * x.d[k]) / r2;
    return out;
  }
  Dual a = (*this)(e.op(0));
  numeric x = as_float(a.v);
  if (name == "sin") return chain(a, GiNaC::sin(x), GiNaC::cos(x));
  if (name == "cos") return chain(a, GiNaC::cos(x), -GiNaC::sin(x));
  if (name == "tan") return chain(a, GiNaC::tan(x), 1 + GiNaC::tan(x) * GiNaC::tan(x));
  if (name == "exp") return chain(a, GiNaC::exp(x), GiNaC::exp(x));
  if (name == "log") return chain(a, GiNaC::log(x), 1 / x);
  if (name == "asin") return chain(a, GiNaC::asin(x), 1 / GiNaC::sqrt(1 - x * x));
  if (name == "acos") return chain(a, GiNaC::acos(x), -1 / GiNaC::sqrt(1 - x * x));
  if (name == "atan") return chain(a, GiNaC::atan(x), 1 / (1 + x * x));
  if (name == "sinh") return chain(a, GiNaC::sinh(x), GiNaC::cosh(x));
  if (name == "cosh") return chain(a, GiNaC::cosh(x), GiNaC::sinh(x));
  if (name == "tanh") return chain(a, GiNaC::tanh(x), 1 - GiNaC::tanh(x) * GiNaC::tanh(x));
  if (name == "abs") return chain(a, GiNaC::abs(x), x.is_negative() ? -1 : 1);
  if (name == "step") return chain(a, x.is_negative() ? 0 : 1, 0);
  throw std::runtime_error(fmt::format("cannot evaluate the function '{}' numerically", name));
}

}  // namespace kanegen::gen
