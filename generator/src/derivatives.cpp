// First derivatives of the equations by the chain rule through the intermediates (forward mode).
#include "kanegen/gen/derivatives.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "chain_rule.h"
#include "derivative_functions.h"

namespace kanegen::gen {
namespace {

using GiNaC::ex;

bool is_trivial(const ex& e) { return GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e); }

ex diff_by(const ex& e, const ex& sym) { return e.diff(GiNaC::ex_to<GiNaC::symbol>(sym)); }

class Differentiator {
 public:
  Differentiator(const System& s, const Equations& eq) : s_(s), eq_(eq) {
    for (const auto& q : s.q) add_variable(q);
    for (const auto& u : s.u) add_variable(u);
    for (const auto& r : s.r) add_variable(r);
    for (const auto& a : s.udot) udot_.emplace(a, 0);
    nz_ = eq.intermediates.size();
    for (size_t k = 0; k < nz_; ++k) z_index_.emplace(eq.intermediates[k].sym, k);
    d_.resize(nz_);
    reads_udot_.assign(nz_, 0);
    for (size_t k = 0; k < nz_; ++k) {
      differentiate_intermediate(k);
      reads_udot_[k] = reads_udot(eq.intermediates[k].def);
    }
  }

  // whether e reads u' (directly or through intermediates)
  bool reads_udot(const ex& e) const {
    for (const ex& sym : symbols_of(e)) {
      if (udot_.count(sym)) return true;
      auto z = z_index_.find(sym);
      if (z != z_index_.end() && z->second < reads_udot_.size() && reads_udot_[z->second]) return true;
    }
    return false;
  }

  // the total derivative of e (of the variables, t, p, u' and intermediates) by variable x
  ex total(const ex& e, size_t x) {
    const ex f = with_differentiable_abs(e);
    ex d = 0;
    for (const ex& sym : symbols_of(f)) {
      auto v = var_index_.find(sym);
      if (v != var_index_.end()) {
        if (v->second == x) d += diff_by(f, sym);
        continue;
      }
      auto z = z_index_.find(sym);
      if (z == z_index_.end()) continue;
      const ex dz = derivative_of(z->second, x);
      if (!dz.is_zero()) d += diff_by(f, sym) * dz;
    }
    return d;
  }

  // whether e depends on variable x (directly or through intermediates)
  bool depends(const ex& e, size_t x) {
    for (const ex& sym : symbols_of(e)) {
      auto v = var_index_.find(sym);
      if (v != var_index_.end() && v->second == x) return true;
      auto z = z_index_.find(sym);
      if (z != z_index_.end() && !derivative_of(z->second, x).is_zero()) return true;
    }
    return false;
  }

  size_t q(size_t i) const { return i; }
  size_t u(size_t i) const { return s_.q.size() + i; }
  size_t r(size_t i) const { return s_.q.size() + s_.u.size() + i; }
  std::vector<Intermediate> take_intermediates() { return std::move(defined_); }

 private:
  void add_variable(const ex& sym) { var_index_.emplace(sym, var_index_.size()); }

  // dz_k/dx, 0 when z_k does not depend on x
  ex derivative_of(size_t k, size_t x) const {
    const auto& dk = d_[k];
    auto it = std::lower_bound(dk.begin(), dk.end(), x, [](const auto& p, size_t v) { return p.first < v; });
    return it != dk.end() && it->first == x ? it->second : ex(0);
  }

  // dz_k/dx for every variable x z_k depends on: the partials of its definition by the variables and
  // intermediates it reads, combined with those intermediates' derivatives
  void differentiate_intermediate(size_t k) {
    const ex def = with_differentiable_abs(eq_.intermediates[k].def);
    std::map<size_t, ex> acc;
    for (const ex& sym : symbols_of(def)) {
      auto v = var_index_.find(sym);
      if (v != var_index_.end()) {
        acc[v->second] += diff_by(def, sym);
        continue;
      }
      auto z = z_index_.find(sym);
      if (z == z_index_.end() || d_[z->second].empty()) continue;
      const ex partial = define(diff_by(def, sym));
      for (const auto& [x, dz] : d_[z->second]) acc[x] += partial * dz;
    }
    for (auto& [x, d] : acc) {
      const ex e = define(d);
      if (!e.is_zero()) d_[k].emplace_back(x, e);
    }
  }

  ex define(const ex& e) {
    if (is_trivial(e)) return e;
    GiNaC::realsymbol sym(fmt::format("dz{}", defined_.size()));
    defined_.push_back({sym, e});
    return sym;
  }

  const System& s_;
  const Equations& eq_;
  size_t nz_ = 0;
  std::map<ex, size_t, GiNaC::ex_is_less> var_index_, z_index_, udot_;
  std::vector<char> reads_udot_;  // per intermediate
  std::vector<std::vector<std::pair<size_t, ex>>> d_;  // per intermediate: (variable, derivative), by variable
  std::vector<Intermediate> defined_;
};

}  // namespace

EquationDerivatives differentiate(const System& s, const Equations& eq) {
  const size_t nq = s.q.size(), nu = s.u.size(), nr = s.r.size();
  Differentiator d(s, eq);
  EquationDerivatives out;
  // R = F - M u'
  for (size_t row = 0; row < nu; ++row) {
    ex residual = eq.forcing[row];
    for (size_t c = 0; c < nu; ++c) residual -= eq.mass_matrix[row * nu + c] * s.udot[c];
    for (size_t j = 0; j < nq; ++j) out.residual_q.push_back(d.total(residual, d.q(j)));
    for (size_t j = 0; j < nu; ++j) out.forcing_u.push_back(d.total(eq.forcing[row], d.u(j)));
    for (size_t j = 0; j < nr; ++j) out.forcing_r.push_back(d.total(eq.forcing[row], d.r(j)));
  }
  for (size_t i = 0; i < nq; ++i) {
    for (size_t j = 0; j < nq; ++j) out.kinematics_q.push_back(d.total(eq.kinematics[i], d.q(j)));
    for (size_t j = 0; j < nu; ++j) out.kinematics_u.push_back(d.total(eq.kinematics[i], d.u(j)));
  }
  for (const OutputGroup& g : s.output_groups) {
    EquationDerivatives::Group dg;
    bool complete = true;
    for (int o : g.outputs) {
      const ex& y = eq.outputs[o];
      complete = complete && !d.reads_udot(y);
      for (size_t j = 0; j < nr && complete; ++j) complete = !d.depends(y, d.r(j));
      for (size_t j = 0; j < nq; ++j) dg.q.push_back(d.total(y, d.q(j)));
      for (size_t j = 0; j < nu; ++j) dg.u.push_back(d.total(y, d.u(j)));
    }
    if (!complete) dg = {};
    out.groups.push_back(std::move(dg));
  }
  out.intermediates = d.take_intermediates();
  return out;
}

}  // namespace kanegen::gen
