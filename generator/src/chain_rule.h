// kanegen generator: derivatives and substitutions of expressions written with the intermediate
// symbols of Equations, without expanding them: every new quantity is itself a new intermediate
// (appended), so the result stays as small as the kinematics it came from.
#pragma once

#include <map>
#include <vector>

#include <ginac/ginac.h>

#include "kanegen/gen/kane.h"

namespace kanegen::gen {

// Equations' intermediates by symbol, and new ones defined on demand
class IntermediateTable {
 public:
  explicit IntermediateTable(Equations& eq);
  // a named intermediate for e unless e is a number or a symbol (then e itself)
  GiNaC::ex define(const GiNaC::ex& e);
  // a given symbol defined as e (a dependent speed, say)
  void add(const GiNaC::realsymbol& sym, const GiNaC::ex& e);
  // the definition of an intermediate symbol, or nullptr for any other expression
  const GiNaC::ex* definition(const GiNaC::ex& sym) const;

 private:
  Equations& eq_;
  std::map<GiNaC::ex, size_t, GiNaC::ex_is_less> index_;
};

// the symbols an expression uses (intermediates included, not looked through)
std::vector<GiNaC::ex> symbols_of(const GiNaC::ex& e);

// the derivative along given rates: D(e) = sum over symbols s of de/ds D(s), with D(s) = rates[s]
// for the symbols listed, D(z) = D(definition of z) for intermediates and 0 otherwise
class Derivative {
 public:
  Derivative(IntermediateTable& table, GiNaC::exmap rates) : table_(table), rates_(std::move(rates)) {}
  GiNaC::ex operator()(const GiNaC::ex& e);

 private:
  GiNaC::ex of_symbol(const GiNaC::ex& s);
  IntermediateTable& table_;
  GiNaC::exmap rates_;
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> memo_;
};

// e with symbols replaced by values, through the intermediates that use them
class Substitution {
 public:
  Substitution(IntermediateTable& table, GiNaC::exmap values) : table_(table), values_(std::move(values)) {}
  GiNaC::ex operator()(const GiNaC::ex& e);

 private:
  GiNaC::ex of_symbol(const GiNaC::ex& s);
  IntermediateTable& table_;
  GiNaC::exmap values_;
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> memo_;
};

// put the intermediates in dependency order (each after those it uses); throws std::runtime_error
// naming one when they depend on each other in a cycle
void sort_intermediates(Equations& eq);

}  // namespace kanegen::gen
