// Autolev listings: the value of an expression (a scalar or a vector), with Autolev's functions.
#pragma once

#include "autolev/listing.h"
#include "autolev/parser.h"

namespace kanegen::gen::autolev {

struct Value {
  bool is_vec = false;
  ex s = 0;
  Vec v;
};

class Evaluator {
 public:
  explicit Evaluator(Listing& l) : l_(l) {}
  // names not declared are constants (MASS and INERTIA declare their values' names, as Autolev does)
  bool declare_unknown = false;

  Value value(const Expr& e);
  ex scalar(const Expr& e, const char* what = "a scalar");
  Vec vector(const Expr& e, const char* what = "a vector");
  // a name given as an argument (a frame, point or body)
  std::string name(const Expr& e, const char* what);
  // the two places in p_A_B> (points) or v_P_N> (a point and a frame), and in w_A_B> (frames),
  // trying every split at the underscores
  std::pair<int, int> two_places(const std::string& vector, bool points, Where at);
  std::pair<int, int> two_frames(const std::string& vector, Where at);

 private:
  Value evaluate(const Expr& e);
  Value arithmetic(const Expr& e);
  ex scalar_named(const Expr& e);
  Vec vector_named(const Expr& e);
  Value call(const Expr& e);
  Value kinematic_call(const std::string& f, const Expr& e);
  Value mechanics_call(const std::string& f, const Expr& e);
  void arity(const Expr& e, size_t lo, size_t hi);
  Where at(const Expr& e) const { return {e.line, e.column}; }

  Listing& l_;
};

// the parts of p_a_b between underscores
std::vector<std::string> split_name(const std::string& n);
// the inertia of a body times a vector, and its kinetic energy
Vec inertia_times(Listing& l, const BodyInfo& b, const Vec& w);
ex kinetic_energy(Listing& l, const BodyInfo& b, Where at);

}  // namespace kanegen::gen::autolev
