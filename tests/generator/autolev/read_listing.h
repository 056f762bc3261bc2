// Test support for the Autolev semantics: a listing's statements read (not resolved).
#pragma once

#include <memory>
#include <string>

#include "autolev/semantics.h"
#include "located_error.h"

namespace kanegen::gen::autolev {

inline std::unique_ptr<Listing> read_listing(const std::string& text, bool permissive = false, const std::string& path = "s.al") {
  auto l = std::make_unique<Listing>(path, permissive);
  StatementReader r(*l);
  for (const auto& st : read_statements(text, path))
    if (!r.read(st)) break;
  return l;
}

inline double as_double(const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double(); }

inline void expect_error(const std::string& text, const std::string& where, const std::string& what, bool permissive = false) {
  gen::testing::expect_located_error([&] { read_listing(text, permissive); }, where, what);
}

// a pendulum's first lines, for statements that need a body, a constant and a coordinate
const std::string kPendulum = "newtonian n\nbodies a\nconstants l\nmotionvariables' q', u'\nq' = u\nsimprot(n, a, 3, q)\n";

}  // namespace kanegen::gen::autolev
