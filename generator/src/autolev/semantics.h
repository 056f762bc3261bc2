// Autolev listings: what each statement means (declarations, kinematics, loads, settings),
// recorded in the Listing. semantics.cpp reads a statement and sends it on; declarations.cpp,
// commands.cpp and assignments.cpp give each kind its meaning. Statements kanegen cannot
// reproduce are errors: constraints always; statements that leave the equations of motion alone
// (linearisation, matrix elements, unknown commands and functions) unless --permissive makes
// them warnings and leaves them out.
#pragma once

#include <initializer_list>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "autolev/evaluate.h"
#include "autolev/lexer.h"
#include "autolev/listing.h"
#include "autolev/parser.h"

namespace kanegen::gen::autolev {

class StatementReader {
 public:
  explicit StatementReader(Listing& l) : l_(l), ev_(l) {}
  // false when the statement ends the listing (EXIT)
  bool read(const Statement& s);

 private:
  bool statement(const Statement& s);
  [[noreturn]] void refuse_constraint(const Token& t);
  bool command(const std::string& head, const Statement& s);
  void declaration(const std::string& head, const Statement& s);
  void frames_and_points(const std::string& head, Parser& p);
  void scalars(const std::string& head, Parser& p);
  void mass(Parser& p);
  void inertia(Parser& p);
  void simprot(Parser& p);
  void two_points(const std::string& head, Parser& p);
  void gravity(Parser& p);
  void load(bool torque, Parser& p, const Statement& s);
  void solve(Parser& p);
  void input(Parser& p);
  void output(Parser& p);
  void units(Parser& p);
  void encode(Parser& p);
  void assignment(const Statement& s, size_t eq);
  void scalar_assignment(const Token& name, int primes, const std::string& op, const Expr& rhs);
  void vector_assignment(const Token& name, const std::string& op, const Expr& rhs);
  void position_assignment(const std::string& name, Where w, const Vec& val, const Expr& rhs);
  void motion_assignment(const std::string& name, bool velocity, Where w, const Vec& val);
  void load_assignment(const std::string& on, bool torque, const std::string& op, Where w, const Vec& val);
  void matrix_assignment(const Token& name, const Expr& rhs);
  void zero_assignment(const Statement& s, const std::string& op, const Expr& rhs);
  // constraints (autolev/constraints.cpp)
  bool constraint_statement(const std::string& head, const Statement& s, size_t eq);
  void indexed_assignment(const std::string& head, const Statement& s, size_t eq);
  void constrain(const Statement& s);
  void unknown_command(const Statement& s);
  bool macro(const Statement& s);
  std::vector<std::string> macro_arguments(const Statement& s);
  Mat3 inertia_in_body_frame(const BodyInfo& body, const Mat3& I, const std::string& about, Where at);
  ex constant_value(const DeclaredName& d);
  double number(const Expr& e, const std::string& what);
  Where at(const Token& t) const { return {t.line, t.column}; }
  Where at(const Expr& e) const { return {e.line, e.column}; }

  Listing& l_;
  Evaluator ev_;
  std::map<std::string, std::vector<std::string>> matrices_;  // name -> its element variables
  int macro_depth_ = 0;
};

// the commands and declarations the importer knows (for "did you mean")
const std::vector<std::string>& known_commands();

// s is one of the names (lower case)
bool one_of(const std::string& s, std::initializer_list<const char*> names);

}  // namespace kanegen::gen::autolev
