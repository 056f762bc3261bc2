// kanegen generator: Equations -> C++ source (stage 3).
//
// One pass of common-subexpression elimination per emitted function over the whole expression
// DAG (intermediate symbols substituted by their definitions, with sharing kept), with numeric
// coefficients stripped so that 2*x and -x share x. Output is deterministic: operands are ordered
// by a structural hash computed from names and numbers only, never from memory addresses.
#pragma once

#include <string>

#include "kanegen/gen/derivatives.h"
#include "kanegen/gen/kane.h"
#include "kanegen/gen/system.h"

namespace kanegen::gen {

struct EmitOptions {
  std::string source_label;  // the model file as named in the banner (e.g. models/x/x.toml)
  bool derivatives = true;   // emit the first derivatives (derivatives.h); else their ABI entries are null
};

struct GeneratedCode {
  std::string header;        // <name>.h
  std::string source;        // <name>.cpp
  // the same with the parameters' defaults and the initial state as zeros: compiled once for all
  // of the model file's values, which are given when it is loaded (Model::set_values)
  std::string source_without_values;
  std::string hash;          // hash of the source text (hex)
  size_t operations = 0;     // arithmetic operations after CSE, all functions
};

GeneratedCode emit_cpp(const System& system, const Equations& equations, const EquationDerivatives& derivatives,
                       const EmitOptions& options);

// FNV-1a 64-bit hash of text, hex (deterministic across machines)
std::string text_hash(const std::string& text);

}  // namespace kanegen::gen
