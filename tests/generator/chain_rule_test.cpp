// Derivatives and substitutions through intermediates (generator/src/chain_rule.cpp) against the
// same done on the expanded expressions.
#include <gtest/gtest.h>

#include "chain_rule.h"

namespace kanegen::gen {
namespace {

using GiNaC::ex;

struct Chain {
  GiNaC::realsymbol x{"x"}, y{"y"}, z0{"z0"}, z1{"z1"};
  Equations eq;
  Chain() {
    eq.intermediates.push_back({z0, GiNaC::sin(x) * y});
    eq.intermediates.push_back({z1, z0 * z0 + x});
  }
  ex expanded(const ex& e) const { return e.subs(z1 == z0 * z0 + x).subs(z0 == GiNaC::sin(x) * y); }
};

double at(const ex& e, const Chain& c, const Equations& eq) {
  GiNaC::exmap v{{c.x, 0.7}, {c.y, -1.3}};
  ex r = e;
  for (int pass = 0; pass < 4; ++pass) {
    for (auto it = eq.intermediates.rbegin(); it != eq.intermediates.rend(); ++it) r = r.subs(it->sym == it->def);
  }
  return GiNaC::ex_to<GiNaC::numeric>(r.subs(v).evalf()).to_double();
}

TEST(ChainRule, DerivativeThroughIntermediatesIsTheExpandedOne) {
  Chain c;
  IntermediateTable table(c.eq);
  ex e = c.z1 * c.y;
  ex d = Derivative(table, {{c.x, 2}, {c.y, 1}})(e);  // along (x', y') = (2, 1)
  ex full = c.expanded(e);
  ex want = full.diff(c.x) * 2 + full.diff(c.y);
  GiNaC::exmap v{{c.x, 0.7}, {c.y, -1.3}};
  EXPECT_NEAR(at(d, c, c.eq), GiNaC::ex_to<GiNaC::numeric>(want.subs(v).evalf()).to_double(), 1e-12);
  EXPECT_GT(c.eq.intermediates.size(), 2u);  // new intermediates for dz0 and dz1
}

TEST(ChainRule, SubstitutionReachesThroughIntermediates) {
  Chain c;
  IntermediateTable table(c.eq);
  ex s = Substitution(table, {{c.y, 0}})(c.z1);
  EXPECT_NEAR(at(s, c, c.eq), 0.7, 1e-15);  // z0 = 0, so z1 = x
}

TEST(ChainRule, SortPutsDefinitionsFirstAndFindsCycles) {
  Chain c;
  std::swap(c.eq.intermediates[0], c.eq.intermediates[1]);
  sort_intermediates(c.eq);
  EXPECT_TRUE(c.eq.intermediates[0].sym.is_equal(c.z0));
  c.eq.intermediates[0].def = c.z1;
  EXPECT_THROW(sort_intermediates(c.eq), std::runtime_error);
}

}  // namespace
}  // namespace kanegen::gen
