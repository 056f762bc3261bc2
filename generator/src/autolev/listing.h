// Autolev listings: what a listing declares and states, as the semantics reads it and the model
// writer writes it. Scalars are GiNaC expressions over the listing's own names: parameters, motion
// variables, their derivatives (placeholders until the kinematic equations are known), specified
// inputs and named variables (kept as symbols, so that a variable may be used before it is
// assigned). Vectors are sums over frames of component triples.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "autolev/algebra.h"
#include "autolev/lexer.h"
#include "kanegen/gen/spec.h"

namespace kanegen::gen::autolev {

using GiNaC::realsymbol;

struct Where {
  int line = 0, column = 0;
};

// thrown by Listing::unsupported with --permissive: the statement is left out
struct SkipStatement {};

struct Diagnostic {
  Where at;
  std::string what;
};

enum class PlaceKind { newtonian, body, frame, point, particle };
struct Place {
  std::string name;
  PlaceKind kind;
  int frame = -1, point = -1;
};

enum class ScalarKind { constant, motion, variable, specified };
struct Scalar {
  Scalar(std::string n, ScalarKind k, Where w, int p = 0)
      : name(n), kind(k), sym(n), d1(n + "'"), d2(n + "''"), at(w), primes(p) {}
  std::string name;
  ScalarKind kind;
  realsymbol sym, d1, d2;  // value, first and second time derivative
  Where at;                // declaration
  int primes = 0;          // primes in the declaration
  int seq = 0;             // declaration order
  bool assigned = false;
  ex value;                // when assigned
  Where assigned_at;
  std::optional<double> default_value;  // CONSTANTS g = 9.81
};

struct PointInfo {
  std::string name;
  Where at;
  bool from_cm = false;  // placed by CM(): not written
};
struct PosEdge {  // P_A_B> = v
  int a, b;
  Vec v;
};
struct KinDef {  // a point's velocity or acceleration as written
  Vec v;
  Where at;
  std::string how;  // "v2pts(...)" or "explicit"
  int from = -1;    // v2pts: the point it is written from
};
struct BodyInfo {
  std::string name;
  int frame = -1, point = -1;  // point: the mass centre (BO) or the particle itself
  bool particle = false;
  ex mass;
  bool has_mass = false;
  std::array<ex, 6> inertia{0, 0, 0, 0, 0, 0};  // about the mass centre in the body's frame
  Where at;
};
struct Load {
  bool torque;
  int on, reaction;  // point or frame; reaction -1 if none
  Vec v;
  Where at;
  std::string text;
};
struct Kinematic {  // q' = rhs
  std::string var;
  ex rhs;
  Where at;
};
struct ExplicitRate {  // w_A_B> or alf_A_B> as written
  bool w;
  int a, b;
  Vec v;
  Where at;
};
struct InputValue {
  double value;
  Where at;
  int primes = 0;  // INPUT q' = ...: an initial speed
};

class Listing {
 public:
  Listing(std::string path, bool permissive);

  // ---- diagnostics: "path:line:col: what" ----
  [[noreturn]] void error(Where at, const std::string& what) const;
  void warn(Where at, const std::string& what);
  // a statement kanegen does not import: an error; with --permissive a warning, and the statement
  // is left out (SkipStatement)
  [[noreturn]] void unsupported(Where at, const std::string& what);
  void note(Where at, const std::string& what);
  std::vector<std::string> formatted(const std::vector<Diagnostic>& d) const;

  // ---- names ----
  Place* place(const std::string& n);
  int frame_of(const std::string& n, Where at);
  int point_of(const std::string& n, Where at);  // BO: the mass centre of body B, NO: the origin of N
  bool is_point_name(const std::string& n);
  int new_point(const std::string& n, Where at);
  int new_frame(const std::string& n, PlaceKind kind, Where at);
  Scalar* scalar(const std::string& n);
  Scalar& declare_scalar(const std::string& n, ScalarKind kind, Where at, int primes = 0);
  std::string frame_name(int f) const { return frames.name(f); }

  // ---- time derivatives (the chain rule over every symbol) ----
  ex dt(const ex& e);
  Vec dt(const Vec& v, int frame) { return frames.dt(v, frame, derivative()); }
  Vec angular_velocity(int f) { return frames.angular_velocity(f, derivative()); }
  Vec angular_acceleration(int f) { return dt(angular_velocity(f), 0); }
  TimeDerivative derivative() {
    return [this](const ex& e) { return dt(e); };
  }
  Vec position(int a, int b, Where at);  // from point a to point b, along the stated relations
  Vec velocity_of(int point, Where at);

  // ---- the final form: q' and q'' replaced by the kinematic equations, u' by <u>_dot ----
  ex fin(const ex& e) const { return e.subs(fin_map); }
  Vec fin(const Vec& v) const;

  static void symbols_of(const ex& e, std::set<ex, GiNaC::ex_is_less>& out);

  std::string path;
  bool permissive;
  Where here;  // the statement being read
  std::vector<Diagnostic> warnings, notes;
  std::vector<std::string> settings;
  realsymbol t{"t"};

  std::map<std::string, Place> places;
  std::map<std::string, Scalar> scalars;
  std::map<ex, std::string, GiNaC::ex_is_less> by_symbol;  // symbol -> scalar key
  FrameTree frames;
  bool has_newtonian = false;
  std::vector<Where> frame_at;
  std::vector<PointInfo> points;
  std::vector<PosEdge> pos_edges;
  std::map<int, KinDef> vel, acc;
  std::vector<BodyInfo> bodies;
  std::map<std::string, int> body_index;
  std::map<std::string, Vec> named_vectors;
  std::vector<Load> loads;
  std::vector<ExplicitRate> explicit_rates;
  Vec gravity;
  bool has_gravity = false;
  int root = -1;
  Where zero_at;
  std::vector<Kinematic> kinematic;
  std::map<std::string, InputValue> inputs;
  std::map<std::string, std::string> units;
  std::vector<std::pair<std::string, Where>> outputs;
  std::set<std::string> skipped;  // names whose assignments --permissive left out

  // derivatives of named variables: X_dt, formed once X is known
  ex derivative_variable(const std::string& key);
  std::map<std::string, realsymbol> dt_var;
  std::vector<std::string> dt_pending;
  bool resolving = false;

  // constraints (autolev/constraints.cpp): the DEPENDENT[i] rows as the named variables
  // DEPENDENT_i, and the dependent speeds CONSTRAIN names (a motion variable's key with its
  // primes, "q1'", or a speed's key)
  std::vector<std::pair<std::string, Where>> dependent_rows, dependent_speeds;
  Where constrain_at;

  // what resolution finds (resolve.cpp)
  std::map<std::string, ex> coordinate;  // coordinate key -> q'
  std::map<std::string, std::string> speed_of;  // coordinate key -> speed name
  std::vector<std::string> order;        // coordinates in the listing's order
  std::map<std::string, realsymbol> implicit_speed, udot_of, implicit_dot;
  GiNaC::exmap fin_map;
  std::vector<int> tree_parent, tree_order;
  std::vector<Vec> tree_vec;
  std::vector<bool> exact;
  std::map<int, GiNaC::exmap> numeric_states;  // seed -> values (resolve.cpp)

 private:
  int body_centre(Place& b);
  int frame_origin(Place& f);
  ex derivative_of(const realsymbol& s);
};

}  // namespace kanegen::gen::autolev
