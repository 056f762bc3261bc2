// Derivatives and substitutions through intermediate symbols, memoised per intermediate.
#include "chain_rule.h"

#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace kanegen::gen {

using GiNaC::ex;

namespace {

bool is_trivial(const ex& e) { return GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e); }

void collect_symbols(const ex& e, std::set<ex, GiNaC::ex_is_less>& out) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    out.insert(e);
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

}  // namespace

IntermediateTable::IntermediateTable(Equations& eq) : eq_(eq) {
  for (size_t i = 0; i < eq.intermediates.size(); ++i) index_[eq.intermediates[i].sym] = i;
}

ex IntermediateTable::define(const ex& e) {
  if (is_trivial(e)) return e;
  GiNaC::realsymbol z(fmt::format("z{}", eq_.intermediates.size()));
  add(z, e);
  return z;
}

void IntermediateTable::add(const GiNaC::realsymbol& sym, const ex& e) {
  index_[sym] = eq_.intermediates.size();
  eq_.intermediates.push_back({sym, e});
}

const ex* IntermediateTable::definition(const ex& sym) const {
  auto it = index_.find(sym);
  return it == index_.end() ? nullptr : &eq_.intermediates[it->second].def;
}

std::vector<ex> symbols_of(const ex& e) {
  std::set<ex, GiNaC::ex_is_less> s;
  collect_symbols(e, s);
  return {s.begin(), s.end()};
}

ex Derivative::operator()(const ex& e) {
  ex sum = 0;
  for (const ex& s : symbols_of(e)) {
    ex ds = of_symbol(s);
    if (!ds.is_zero()) sum += e.diff(GiNaC::ex_to<GiNaC::symbol>(s)) * ds;
  }
  return sum;
}

ex Derivative::of_symbol(const ex& s) {
  auto r = rates_.find(s);
  if (r != rates_.end()) return r->second;
  auto m = memo_.find(s);
  if (m != memo_.end()) return m->second;
  // a copy: defining new intermediates moves the stored ones
  const ex* found = table_.definition(s);
  ex d = 0;
  if (found) {
    ex def = *found;
    d = table_.define((*this)(def));
  }
  memo_.emplace(s, d);
  return d;
}

ex Substitution::operator()(const ex& e) {
  GiNaC::exmap changed;
  for (const ex& s : symbols_of(e)) {
    ex v = of_symbol(s);
    if (!v.is_equal(s)) changed[s] = v;
  }
  return changed.empty() ? e : e.subs(changed, GiNaC::subs_options::no_pattern);
}

ex Substitution::of_symbol(const ex& s) {
  auto r = values_.find(s);
  if (r != values_.end()) return r->second;
  auto m = memo_.find(s);
  if (m != memo_.end()) return m->second;
  const ex* found = table_.definition(s);
  ex v = s;
  if (found) {
    ex def = *found;
    ex d = (*this)(def);
    if (!d.is_equal(def)) v = table_.define(d);
  }
  memo_.emplace(s, v);
  return v;
}

void sort_intermediates(Equations& eq) {
  const size_t n = eq.intermediates.size();
  std::map<ex, size_t, GiNaC::ex_is_less> index;
  for (size_t i = 0; i < n; ++i) index[eq.intermediates[i].sym] = i;
  std::vector<std::vector<size_t>> uses(n);
  for (size_t i = 0; i < n; ++i)
    for (const ex& s : symbols_of(eq.intermediates[i].def)) {
      auto it = index.find(s);
      if (it != index.end()) uses[i].push_back(it->second);
    }
  // depth-first, iterative: 0 unvisited, 1 on the stack, 2 placed
  std::vector<int> state(n, 0);
  std::vector<Intermediate> out;
  out.reserve(n);
  for (size_t root = 0; root < n; ++root) {
    if (state[root]) continue;
    std::vector<std::pair<size_t, size_t>> stack{{root, 0}};
    state[root] = 1;
    while (!stack.empty()) {
      auto& [i, next] = stack.back();
      if (next < uses[i].size()) {
        size_t j = uses[i][next++];
        if (state[j] == 1)
          throw std::runtime_error(fmt::format("the intermediate '{}' depends on itself",
                                               eq.intermediates[j].sym.get_name()));
        if (state[j] == 0) {
          state[j] = 1;
          stack.push_back({j, 0});
        }
        continue;
      }
      state[i] = 2;
      out.push_back(eq.intermediates[i]);
      stack.pop_back();
    }
  }
  eq.intermediates = std::move(out);
}

}  // namespace kanegen::gen
