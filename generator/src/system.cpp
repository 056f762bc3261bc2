// ModelSpec -> System: resolve every name, parse every expression, check the kinematic tree.
#include "kanegen/gen/system.h"

#include "expression_syntax.h"

#include <algorithm>
#include <functional>
#include <random>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>

namespace kanegen::gen {
namespace {

using GiNaC::ex;
using GiNaC::realsymbol;

// what an expression may depend on
enum Dep : unsigned {
  kParam = 1, kQ = 2, kU = 4, kT = 8, kInput = 16, kUdot = 32, kOutput = 64,
  kStatic = kParam,                              // masses, inertias, gravity
  kGeometry = kParam | kQ | kT,                  // positions and angles
  kKinematic = kParam | kQ | kU | kT,            // q' = G(q, u)
  kLoad = kParam | kQ | kU | kT | kInput,        // forces and torques
  kAny = kLoad | kUdot | kOutput,                // outputs
};

const std::set<std::string> kReserved = {
    "t", "Pi", "I", "Euler", "Catalan", "sin", "cos", "tan", "exp", "log", "sqrt", "abs", "asin", "acos",
    "atan", "atan2", "sinh", "cosh", "tanh", "step", "pow", "kinetic_energy", "gravity_energy",
    "elastic_energy", "deflection",
    // C++ words a generated name could collide with
    "double", "const", "int", "return", "if", "else",
    "for", "while", "auto", "static", "void", "struct", "class", "namespace", "std", "new", "delete"};

class Builder {
 public:
  explicit Builder(const ModelSpec& spec) : spec_(spec) {}

  System build() {
    sys_.name = spec_.name;
    sys_.description = spec_.description;
    sys_.source = spec_.file;
    sys_.files = spec_.files;
    static const std::regex id("[A-Za-z_][A-Za-z0-9_]*");
    if (!std::regex_match(spec_.name, id) || spec_.name == "abi" || spec_.name == "entry_fn")
      throw ModelError(SourceLoc{spec_.file, 1, 1},
                       fmt::format("model name '{}' is not a usable C identifier (set name = \"...\")", spec_.name));
    declare_scalars();
    declare_places();
    build_tree();
    build_loads();
    build_outputs();
    attempt("elastic_energy", [&] { check_elastic_energy_defined(); });
    build_output_groups();
    for (const auto& c : spec_.constraints) attempt(c.name, [&] { build_constraint(c); });
    attempt("constraints", [&] { check_dependent_speeds(); });
    throw_if_errors();
    check_coordinates_used();
    return std::move(sys_);
  }

 private:
  // ---- errors ------------------------------------------------------------------------------
  // every element is built in attempt(): its error is kept and the build goes on, so that one run
  // reports every independent error. A name that failed is remembered; a later use of it throws
  // DependentError, which is not reported again.
  struct DependentError {};
  template <class Step>
  void attempt(const std::string& name, Step&& step) {
    try {
      step();
    } catch (const DependentError&) {
      failed_.insert(name);
    } catch (const ModelError& e) {
      if (std::none_of(errors_.begin(), errors_.end(), [&](const ModelError& x) { return x.what() == std::string(e.what()); }))
        errors_.push_back(e);
      failed_.insert(name);
    } catch (const std::out_of_range&) {
      // a lookup of something an earlier error left unbuilt
      if (errors_.empty()) throw;
      failed_.insert(name);
    }
    visiting_.clear();
  }
  // a name that is unknown: a ModelError, or DependentError when its declaration failed
  [[noreturn]] void unknown_name(const std::string& name, const SourceLoc& loc, const std::string& what) {
    if (failed_.count(name)) throw DependentError{};
    throw ModelError(loc, what);
  }
  void throw_if_errors() {
    if (errors_.size() == 1) throw errors_.front();
    if (!errors_.empty()) throw ModelErrors(errors_);
  }

  // ---- names -------------------------------------------------------------------------------
  void check_identifier(const std::string& name, const SourceLoc& loc, const std::string& what) {
    static const std::regex id("[A-Za-z_][A-Za-z0-9_]*");
    static const std::regex temp("z[0-9]+");
    if (!std::regex_match(name, id))
      throw ModelError(loc, fmt::format("{} '{}' is not a valid name (letters, digits, _; not starting with a digit)",
                                        what, name));
    if (kReserved.count(name) || std::regex_match(name, temp) || name.rfind("kg_", 0) == 0)
      throw ModelError(loc, fmt::format("{} '{}': the name is reserved", what, name));
  }

  void declare_symbol(const std::string& name, const SourceLoc& loc, const std::string& what, Dep dep,
                      const ex& value, bool checked = false) {
    if (!checked) check_identifier(name, loc, what);
    auto it = scalar_loc_.find(name);
    if (it != scalar_loc_.end())
      throw ModelError(loc, fmt::format("duplicate name '{}' ({}; first declared at {})", name, what, it->second.str()));
    scalar_loc_[name] = loc;
    table_[name] = value;
    dep_of_[name] = dep;
  }

  // parse text; every symbol must be declared and allowed in this context
  ex parse(const ExprText& x, unsigned allowed, const std::string& what) {
    GiNaC::symtab tab;
    for (auto& [n, v] : table_)
      if ((dep_of_[n] & ~allowed) == 0) tab[n] = v;
    GiNaC::parser reader(tab, true);
    ex e;
    try {
      e = reader(x.text);
    } catch (const GiNaC::parse_error& err) {
      if (auto fault = find_syntax_fault(x.text))
        throw ModelError(at(x, fault->offset), fmt::format("{}: cannot parse \"{}\": {}", what, x.text, fault->what));
      throw ModelError(x.loc, fmt::format("{}: cannot parse \"{}\": {}", what, x.text, clean(err.what())));
    } catch (const std::exception& err) {
      std::string msg = err.what();
      std::smatch m;
      static const std::regex unknown("symbol \"([^\"]*)\" not found");
      if (std::regex_search(msg, m, unknown)) {
        std::string name = m[1];
        auto it = dep_of_.find(name);
        if (it != dep_of_.end())
          throw ModelError(at(x, find_name(x.text, name)),
                           fmt::format("{} may not depend on {} '{}'", what, dep_name(it->second), name));
        unknown_name(name, at(x, find_name(x.text, name)), fmt::format("{}: unknown symbol '{}' in \"{}\"", what, name, x.text));
      }
      if (auto fault = find_syntax_fault(x.text))
        throw ModelError(at(x, fault->offset), fmt::format("{}: cannot parse \"{}\": {}", what, x.text, fault->what));
      throw ModelError(x.loc, fmt::format("{}: cannot parse \"{}\": {}", what, x.text, clean(msg)));
    }
    check_printable(e, x, what);
    return e;
  }
  // only what the code printer has a real-valued C++ form for: real numbers, Pi, + - * / ^ and the
  // listed functions (their value at numeric arguments real too)
  void check_printable(const ex& e, const ExprText& x, const std::string& what) {
    static const std::set<std::string> functions = {"sin",  "cos",  "tan",  "exp",  "log",  "asin", "acos",
                                                    "atan", "atan2", "sinh", "cosh", "tanh", "abs"};
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      if (!GiNaC::ex_to<GiNaC::numeric>(e).is_real())
        throw ModelError(x.loc, fmt::format("{}: \"{}\" has the complex number {}", what, x.text, print(e)));
      return;
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) return;
    if (GiNaC::is_a<GiNaC::constant>(e)) {
      if (e.is_equal(GiNaC::Pi)) return;
      throw ModelError(x.loc, fmt::format("{}: constant '{}' is not supported (only Pi)", what, print(e)));
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
      std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
      if (!functions.count(name))
        throw ModelError(x.loc, fmt::format("{}: function '{}' is not supported (sin cos tan exp log sqrt abs asin "
                                            "acos atan atan2 sinh cosh tanh)", what, name));
      bool numeric_args = true;
      for (size_t i = 0; i < e.nops(); ++i) numeric_args = numeric_args && GiNaC::is_a<GiNaC::numeric>(e.op(i).evalf());
      if (numeric_args) {
        ex v = e.evalf();
        if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
          throw ModelError(x.loc, fmt::format("{}: {} is not a real number", what, print(e)));
      }
    } else if (!GiNaC::is_a<GiNaC::add>(e) && !GiNaC::is_a<GiNaC::mul>(e) && !GiNaC::is_a<GiNaC::power>(e)) {
      throw ModelError(x.loc, fmt::format("{}: \"{}\" is not a scalar expression", what, x.text));
    }
    for (size_t i = 0; i < e.nops(); ++i) check_printable(e.op(i), x, what);
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(0)) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
      ex v = e.evalf();
      if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
        throw ModelError(x.loc, fmt::format("{}: {} is not a real number", what, print(e)));
    }
  }
  // the place in the file of an offset into a string value (after its opening quote); the
  // string's own place when the offset is unknown or the value is not a one-line string
  static SourceLoc at(const ExprText& x, size_t offset) {
    SourceLoc l = x.loc;
    if (offset != std::string::npos && x.text.find('\n') == std::string::npos) l.column += 1 + static_cast<int>(offset);
    return l;
  }
  static std::string print(const ex& e) {
    std::ostringstream o;
    o << e;
    return o.str();
  }
  static std::string clean(std::string s) {
    static const std::regex prefix("^GiNaC: parse error at line [0-9]+, column [0-9]+: ");
    static const std::regex suffix("\\s*\\[GiNaC::[\\s\\S]*$");
    s = std::regex_replace(s, prefix, "");
    s = std::regex_replace(s, suffix, "");
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
  }
  static std::string dep_name(unsigned d) {
    switch (d) {
      case kParam: return "parameter";
      case kQ: return "coordinate";
      case kU: return "speed";
      case kT: return "time";
      case kInput: return "input";
      case kUdot: return "acceleration";
      case kOutput: return "output";
      default: return "variable";
    }
  }
  Vec3 parse3(const Vec3Text& v, unsigned allowed, const std::string& what) {
    return {parse(v[0], allowed, what), parse(v[1], allowed, what), parse(v[2], allowed, what)};
  }

  void declare_scalars() {
    table_["t"] = sys_.t;
    dep_of_["t"] = kT;
    for (const auto& c : spec_.constants)
      attempt(c.name, [&] {
        ex v = parse(c.value, 0, fmt::format("constant '{}'", c.name)).evalf();
        if (!GiNaC::is_a<GiNaC::numeric>(v))
          throw ModelError(c.value.loc, fmt::format("constant '{}' must be a number or an expression of numbers and "
                                                    "earlier constants", c.name));
        declare_symbol(c.name, c.loc, "constant", Dep(0), v);
      });
    for (const auto& p : spec_.parameters)
      attempt(p.name, [&] {
        realsymbol s(p.name);
        declare_symbol(p.name, p.loc, "parameter", kParam, s);
        sys_.p.push_back(s);
        sys_.p_names.push_back(p.name);
        sys_.p_units.push_back(p.unit);
        sys_.p_defaults.push_back(p.value);
      });
    std::map<std::string, const FixedCoordinateSpec*> fixed;
    for (const auto& f : spec_.fixed)
      attempt(f.name, [&] {
        auto c = std::find_if(spec_.coordinates.begin(), spec_.coordinates.end(),
                              [&](const CoordinateSpec& x) { return x.name == f.name; });
        if (c == spec_.coordinates.end())
          throw ModelError(f.loc, fmt::format("fix: there is no coordinate named '{}'", f.name));
        fixed[f.name] = &f;
      });
    if (spec_.coordinates.size() == fixed.size())
      throw ModelError(SourceLoc{spec_.file, 1, 1}, "the model has no free [[coordinate]]: nothing can move");
    for (const auto& c : spec_.coordinates) attempt(c.name, [&] { declare_coordinate(c, fixed); });
    for (const auto& r : spec_.inputs)
      attempt(r.name, [&] {
        realsymbol s(r.name);
        declare_symbol(r.name, r.loc, "input", kInput, s);
        sys_.r.push_back(s);
        sys_.r_names.push_back(r.name);
      });
    sys_.qdot.assign(sys_.u.begin(), sys_.u.end());
    for (const auto& c : spec_.coordinates)
      if (!fixed.count(c.name) && q_index_.count(c.name)) attempt(c.name, [&] { declare_kinematics(c); });
    // every speed must move something: else its row of M is zero
    for (size_t k = 0; k < sys_.u.size(); ++k) {
      bool used = false;
      for (const auto& g : sys_.qdot) used = used || g.has(sys_.u[k]);
      if (!used && errors_.empty())
        attempt(sys_.u_names[k], [&] {
          throw ModelError(scalar_loc_[sys_.u_names[k]],
                           fmt::format("speed '{}' appears in no kinematic equation (qdot): it would move nothing",
                                       sys_.u_names[k]));
        });
    }
    declare_variables();
    attempt("gravity", [&] { sys_.gravity = spec_.gravity ? parse3(*spec_.gravity, kStatic, "gravity") : Vec3{0, 0, 0}; });
  }

  void declare_coordinate(const CoordinateSpec& c, const std::map<std::string, const FixedCoordinateSpec*>& fixed) {
    if (auto f = fixed.find(c.name); f != fixed.end()) {
      // a frozen coordinate is a constant, its speed and acceleration are zero
      declare_symbol(c.name, c.loc, "coordinate", Dep(0), f->second->value);
      declare_symbol(c.speed, c.loc, "speed", Dep(0), 0);
      declare_symbol(c.speed + "_dot", c.loc, "acceleration", Dep(0), 0);
      fixed_value_[c.name] = f->second->value;
      return;
    }
    realsymbol q(c.name), u(c.speed), ud(c.speed + "_dot");
    declare_symbol(c.name, c.loc, "coordinate", kQ, q);
    declare_symbol(c.speed, c.loc, "speed", kU, u);
    declare_symbol(c.speed + "_dot", c.loc, "acceleration", kUdot, ud);
    sys_.q.push_back(q);
    sys_.u.push_back(u);
    sys_.udot.push_back(ud);
    sys_.q_names.push_back(c.name);
    sys_.u_names.push_back(c.speed);
    sys_.q_initial.push_back(c.initial);
    sys_.u_initial.push_back(c.initial_speed);
    q_index_[c.name] = static_cast<int>(sys_.q.size()) - 1;
  }

  // q' = G: the speed itself, or the expression given, linear in the speeds
  void declare_kinematics(const CoordinateSpec& c) {
    int i = q_index_[c.name];
    if (c.qdot.empty()) return;
    ex g = parse(c.qdot, kKinematic, fmt::format("qdot of coordinate '{}'", c.name));
    for (const auto& uk : sys_.u)
      for (const auto& uj : sys_.u)
        if (g.diff(uk).has(uj))
          throw ModelError(c.qdot.loc, fmt::format("qdot of coordinate '{}' is not linear in the speeds (it has '{}' "
                                                   "times '{}')", c.name, uk.get_name(), uj.get_name()));
    sys_.qdot[i] = g;
  }

  // named expressions: the name stands for its expression everywhere after it
  void declare_variables() {
    for (const auto& v : spec_.variables) attempt(v.name, [&] { declare_variable(v); });
  }
  void declare_variable(const VariableSpec& v) {
    std::string what = fmt::format("variable '{}'", v.name);
    ex e = parse(v.expr, kLoad, what);
    unsigned dep = 0;
    if (e.has(sys_.t)) dep |= kT;
    for (const auto& x : sys_.q) dep |= e.has(x) ? kQ : 0;
    for (const auto& x : sys_.u) dep |= e.has(x) ? kU : 0;
    for (const auto& x : sys_.r) dep |= e.has(x) ? kInput : 0;
    for (const auto& x : sys_.p) dep |= e.has(x) ? kParam : 0;
    declare_symbol(v.name, v.loc, "variable", Dep(dep == 0 ? kParam : dep), e);
    if (v.output) variable_outputs_.push_back({v.name, e});
  }

  // ---- frames, bodies, points ----------------------------------------------------------------
  void declare_place(const std::string& name, const SourceLoc& loc, const std::string& what) {
    check_identifier(name, loc, what);
    auto it = place_loc_.find(name);
    if (it != place_loc_.end())
      throw ModelError(loc, fmt::format("duplicate name '{}' ({}; first declared at {})", name, what, it->second.str()));
    place_loc_[name] = loc;
  }

  void declare_places() {
    declare_place(spec_.newtonian, SourceLoc{spec_.file, 1, 1}, "newtonian frame");
    for (size_t i = 0; i < spec_.bodies.size(); ++i)
      attempt(spec_.bodies[i].name, [&] {
        declare_place(spec_.bodies[i].name, spec_.bodies[i].loc, "body");
        body_spec_[spec_.bodies[i].name] = static_cast<int>(i);
      });
    for (size_t i = 0; i < spec_.frames.size(); ++i)
      attempt(spec_.frames[i].name, [&] {
        declare_place(spec_.frames[i].name, spec_.frames[i].loc, "frame");
        frame_spec_[spec_.frames[i].name] = static_cast<int>(i);
      });
    for (size_t i = 0; i < spec_.points.size(); ++i)
      attempt(spec_.points[i].name, [&] {
        const auto& p = spec_.points[i];
        check_identifier(p.name, p.loc, "point");
        bool own_centre = body_spec_.count(p.name) && spec_.bodies[body_spec_[p.name]].mass_centre_point == p.name;
        if (point_spec_.count(p.name) || (place_loc_.count(p.name) && !own_centre))
          throw ModelError(p.loc, fmt::format("duplicate name '{}' (point)", p.name));
        point_spec_[p.name] = static_cast<int>(i);
      });
    for (size_t i = 0; i < spec_.joints.size(); ++i)
      attempt(spec_.joints[i].name, [&] {
        const auto& j = spec_.joints[i];
        check_identifier(j.name, j.loc, "joint");
        if (!body_spec_.count(j.child)) {
          if (j.child == spec_.newtonian)
            throw ModelError(j.loc, fmt::format("joint '{}': the newtonian frame '{}' cannot be a child", j.name, j.child));
          unknown_name(j.child, j.loc, fmt::format("joint '{}': child '{}' is not a body", j.name, j.child));
        }
        if (!body_spec_.count(j.parent) && j.parent != spec_.newtonian)
          unknown_name(j.parent, j.loc, fmt::format("joint '{}': parent '{}' is neither a body nor the newtonian frame '{}'",
                                              j.name, j.parent, spec_.newtonian));
        auto it = joint_of_child_.find(j.child);
        if (it != joint_of_child_.end())
          throw ModelError(j.loc, fmt::format("joint '{}' closes a loop: body '{}' already has parent joint '{}' "
                                              "(closed kinematic loops are not supported)",
                                              j.name, j.child, spec_.joints[it->second].name));
        joint_of_child_[j.child] = static_cast<int>(i);
      });
    sys_.frames.push_back(Frame{spec_.newtonian, -1, {}, 0});
    sys_.points.push_back(Point{"O", 0, -1, {0, 0, 0}});
    frame_index_[spec_.newtonian] = 0;
  }

  int add_point(const std::string& name, int frame, int base, const Vec3& s) {
    sys_.points.push_back(Point{name, frame, base, s});
    return static_cast<int>(sys_.points.size()) - 1;
  }

  std::vector<SimpleRotation> rotations(const std::vector<RotationSpec>& rs, const std::string& what) {
    std::vector<SimpleRotation> out;
    for (const auto& r : rs) out.push_back(SimpleRotation{r.axis - 'x', parse(r.angle, kGeometry, what)});
    return out;
  }

  ex coordinate(const std::string& name, const SourceLoc& loc, const std::string& what) {
    if (auto f = fixed_value_.find(name); f != fixed_value_.end()) return f->second;
    auto it = q_index_.find(name);
    if (it == q_index_.end()) throw ModelError(loc, fmt::format("{}: '{}' is not a coordinate", what, name));
    return sys_.q[it->second];
  }

  // frame index of a body, [[frame]] or the newtonian frame, building it (and its ancestors) on demand
  int resolve_frame(const std::string& name, const SourceLoc& where) {
    auto f = frame_index_.find(name);
    if (f != frame_index_.end()) return f->second;
    if (!visiting_.insert(name).second)
      throw ModelError(where, fmt::format("'{}' is its own ancestor: the frames/joints form a loop", name));
    int idx;
    if (frame_spec_.count(name)) {
      const FrameSpec& fs = spec_.frames[frame_spec_[name]];
      if (!place_loc_.count(fs.parent))
        throw ModelError(fs.loc, fmt::format("frame '{}': parent '{}' is not a body or frame", name, fs.parent));
      int parent = resolve_frame(fs.parent, fs.loc);
      sys_.frames.push_back(
          Frame{name, parent, rotations(fs.rotations, fmt::format("frame '{}' rotation", name)), sys_.frames[parent].origin});
      idx = static_cast<int>(sys_.frames.size()) - 1;
    } else if (body_spec_.count(name)) {
      const BodySpec& bs = spec_.bodies[body_spec_[name]];
      auto j = joint_of_child_.find(name);
      if (!bs.parent.empty()) {
        // oriented directly, like a [[frame]]
        if (j != joint_of_child_.end())
          throw ModelError(bs.loc, fmt::format("body '{}' has a 'parent' and the joint '{}': give one", name,
                                               spec_.joints[j->second].name));
        if (!place_loc_.count(bs.parent))
          throw ModelError(bs.loc, fmt::format("body '{}': parent '{}' is not a body or frame", name, bs.parent));
        int parent = resolve_frame(bs.parent, bs.loc);
        sys_.frames.push_back(Frame{name, parent, rotations(bs.rotations, fmt::format("body '{}' rotation", name)),
                                    sys_.frames[parent].origin});
        idx = static_cast<int>(sys_.frames.size()) - 1;
      } else {
        if (j == joint_of_child_.end() && !errors_.empty()) throw DependentError{};  // likely a joint that failed
        if (j == joint_of_child_.end())
          throw ModelError(bs.loc, fmt::format("body '{}' is not connected: no joint has it as child (or give "
                                               "'parent' and 'mass_centre_point')", name));
        idx = build_joint(spec_.joints[j->second]);
      }
    } else {
      unknown_name(name, where, fmt::format("'{}' is not a body or frame", name));
    }
    visiting_.erase(name);
    frame_index_[name] = idx;
    return idx;
  }

  // the joint's point on its parent: (base point, offset vector in the parent frame)
  std::pair<int, Vec3> joint_location(const JointSpec& j, int parent_frame) {
    if (!j.location.point.empty()) {
      int pt = resolve_point(j.location.point, j.location.loc);
      return {pt, Vec3{0, 0, 0}};
    }
    return {sys_.frames[parent_frame].origin,
            parse3(j.location.vector, kGeometry, fmt::format("joint '{}' location", j.name))};
  }

  int build_joint(const JointSpec& j) {
    int parent = resolve_frame(j.parent, j.loc);
    std::string what = fmt::format("joint '{}'", j.name);
    auto [base, offset] = joint_location(j, parent);
    std::vector<SimpleRotation> rot = rotations(j.rotations, what + " rotation");
    Vec3 trans{0, 0, 0};
    int ax = j.axis - 'x';
    int a = (ax + 1) % 3, b = (ax + 2) % 3;  // the in-plane axes normal to `axis`
    auto motion = [&]() { return parse(j.motion, kGeometry, what + (j.type == JointType::slider ? " distance" : " angle")); };
    std::vector<std::pair<int, ex>> spring_dirs;  // compliant: axis and coordinate per spring
    switch (j.type) {
      case JointType::pin:
        rot.push_back({ax, motion()});
        break;
      case JointType::slider:
        trans[ax] = motion();
        break;
      case JointType::planar:
        trans[a] = coordinate(j.coordinates[0], j.loc, what);
        trans[b] = coordinate(j.coordinates[1], j.loc, what);
        rot.push_back({ax, coordinate(j.coordinates[2], j.loc, what)});
        break;
      case JointType::weld:
        break;
      case JointType::spherical:
        for (int k = 0; k < 3; ++k) rot.push_back({j.sequence[k] - 'x', coordinate(j.coordinates[k], j.loc, what)});
        break;
      case JointType::compliant: {
        rot.push_back({ax, motion()});
        if (j.translation.size() == 2) {
          spring_dirs = {{a, coordinate(j.translation[0], j.loc, what)}, {b, coordinate(j.translation[1], j.loc, what)}};
        } else {
          spring_dirs = {{j.translation_axis - 'x', coordinate(j.translation[0], j.loc, what)}};
        }
        for (auto& [axis, c] : spring_dirs) trans[axis] = trans[axis] + c;
        break;
      }
    }
    // the child's origin moves with the parent frame, offset by location + translation
    Vec3 s{offset[0] + trans[0], offset[1] + trans[1], offset[2] + trans[2]};
    int origin = add_point(j.child + ".origin", parent, base, s);
    sys_.frames.push_back(Frame{j.child, parent, rot, origin});
    int child = static_cast<int>(sys_.frames.size()) - 1;
    if (j.type == JointType::pin || j.type == JointType::compliant)
      joint_axes_[j.name] = JointAxis{parent, child, ax, rot.back().angle};
    // compliant: spring-damper between the two joint points, along the parent's axes
    if (j.type == JointType::compliant) {
      int parent_pt = base;
      if (j.location.point.empty()) parent_pt = add_point(j.name + ".parent_point", parent, base, offset);
      Vec3 f{0, 0, 0};
      for (size_t k = 0; k < spring_dirs.size(); ++k)
        f[spring_dirs[k].first] = parse(j.spring[k], kLoad, what + " spring");
      sys_.forces.push_back(Force{j.name + ".spring", origin, parent, parent_pt, f});
    }
    return child;
  }

  int resolve_point(const std::string& name, const SourceLoc& where) {
    auto it = point_index_.find(name);
    if (it != point_index_.end()) return it->second;
    auto sp = point_spec_.find(name);
    if (sp == point_spec_.end()) unknown_name(name, where, fmt::format("unknown point '{}'", name));
    const PointSpec& ps = spec_.points[sp->second];
    const std::string& frame_name = ps.body.empty() ? ps.frame : ps.body;
    if (!place_loc_.count(frame_name))
      throw ModelError(ps.loc, fmt::format("point '{}': '{}' is not a body or frame", name, frame_name));
    if (!visiting_.insert("point:" + name).second)
      throw ModelError(ps.loc, fmt::format("point '{}' depends on itself through joint locations or 'from'", name));
    int frame = resolve_frame(frame_name, ps.loc);
    Vec3 s = parse3(ps.position, kGeometry, fmt::format("point '{}' position", name));
    int base = sys_.frames[frame].origin;
    if (!ps.from.empty()) {
      if (!point_spec_.count(ps.from))
        throw ModelError(ps.loc, fmt::format("point '{}': 'from' names no [[point]] '{}'", name, ps.from));
      base = resolve_point(ps.from, ps.loc);
    }
    int idx = add_point(name, frame, base, s);
    if (ps.velocity) explicit_kinematics(ps, sys_.points[idx]);
    visiting_.erase("point:" + name);
    point_index_[name] = idx;
    return idx;
  }

  // velocity and acceleration as written; a = sum_r v_r u_r' + a0 with v_r = dv/du_r (checked at
  // random values of every symbol, as exact symbolic equality would need simplification)
  void explicit_kinematics(const PointSpec& ps, Point& p) {
    std::string what = fmt::format("point '{}'", ps.name);
    p.explicit_kinematics = true;
    p.velocity = parse3(*ps.velocity, kKinematic, what + " velocity");
    p.acceleration = parse3(*ps.acceleration, kKinematic | kUdot, what + " acceleration");
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(0.2, 1.3);
    GiNaC::exmap at;
    for (auto* group : {&sys_.q, &sys_.u, &sys_.p, &sys_.udot})
      for (const auto& x : *group) at[x] = d(rng);
    at[sys_.t] = d(rng);
    for (int c = 0; c < 3; ++c)
      for (size_t k = 0; k < sys_.u.size(); ++k) {
        ex vr = p.velocity[c].diff(sys_.u[k]).subs(at).evalf();
        ex diff = p.acceleration[c].diff(sys_.udot[k]).subs(at).evalf() - vr;
        ex scale = GiNaC::abs(vr) + 1;
        if (!GiNaC::is_a<GiNaC::numeric>(diff) || GiNaC::abs(diff).evalf() > 1e-9 * scale)
          throw ModelError((*ps.acceleration)[c].loc,
                           fmt::format("{}: the acceleration's coefficient of '{}' is not d(velocity)/d('{}') "
                                       "(component {})", what, sys_.udot[k].get_name(), sys_.u[k].get_name(), c + 1));
      }
  }

  void build_tree() {
    for (const auto& b : spec_.bodies) attempt(b.name, [&] { resolve_frame(b.name, b.loc); });
    for (const auto& f : spec_.frames) attempt(f.name, [&] { resolve_frame(f.name, f.loc); });
    for (const auto& p : spec_.points) attempt(p.name, [&] { resolve_point(p.name, p.loc); });
    for (const auto& b : spec_.bodies)
      attempt(b.name, [&] {
        std::string what = fmt::format("body '{}'", b.name);
        Body body;
        body.name = b.name;
        body.frame = frame_index_[b.name];
        body.mass = parse(b.mass, kStatic, what + " mass");
        if (!b.mass_centre_point.empty()) {
          if (!point_spec_.count(b.mass_centre_point))
            throw ModelError(b.loc, fmt::format("{}: 'mass_centre_point' names no [[point]] '{}'", what,
                                                b.mass_centre_point));
          body.mass_centre = point_index_.at(b.mass_centre_point);
          body.jointless = true;
        } else {
          Vec3 c = parse3(b.mass_centre, kGeometry, what + " mass centre");
          body.mass_centre = add_point(b.name + ".mass_centre", body.frame, sys_.frames[body.frame].origin, c);
        }
        ex in[6];
        for (int k = 0; k < 6; ++k) in[k] = parse(b.inertia[k], kStatic, what + " inertia");
        body.inertia = {{{in[0], in[3], in[5]}, {in[3], in[1], in[4]}, {in[5], in[4], in[2]}}};
        sys_.bodies.push_back(body);
        body_index_[b.name] = static_cast<int>(sys_.bodies.size()) - 1;
      });
  }

  // ---- loads ---------------------------------------------------------------------------------
  int frame_ref(const std::string& name, const SourceLoc& loc, const std::string& what) {
    if (!place_loc_.count(name)) unknown_name(name, loc, fmt::format("{}: '{}' is not a body or frame", what, name));
    return frame_index_.at(name);
  }

  void build_loads() {
    for (const auto& f : spec_.forces)
      attempt(f.name, [&] {
        std::string what = fmt::format("force '{}'", f.name);
        Force F{f.name, resolve_point_or_origin(f.point, f.loc), frame_ref(f.frame, f.loc, what), -1,
                parse3(f.vector, kLoad, what)};
        if (!f.reaction.empty()) F.reaction = resolve_point_or_origin(f.reaction, f.loc);
        sys_.forces.push_back(F);
      });
    for (const auto& t : spec_.torques)
      attempt(t.name, [&] {
        std::string what = fmt::format("torque '{}'", t.name);
        Torque T{t.name, frame_ref(t.body, t.loc, what), frame_ref(t.frame, t.loc, what), -1,
                 parse3(t.vector, kLoad, what)};
        if (!t.reaction.empty()) T.reaction = frame_ref(t.reaction, t.loc, what);
        sys_.torques.push_back(T);
      });
    for (const auto& ts : spec_.torsional_springs) attempt(ts.name, [&] { build_torsional_spring(ts); });
    for (const auto& s : spec_.springs)
      attempt(s.name, [&] {
        std::string what = fmt::format("spring '{}'", s.name);
        sys_.springs.push_back(Spring{s.name, resolve_point_or_origin(s.points[0], s.loc),
                                      resolve_point_or_origin(s.points[1], s.loc),
                                      parse(s.stiffness, kLoad, what + " stiffness"),
                                      parse(s.damping, kLoad, what + " damping"),
                                      s.rest_length.empty() ? ex(0) : parse(s.rest_length, kLoad, what + " rest length"),
                                      !s.rest_length.empty()});
      });
  }

  // the torque about a pin or compliant joint's axis, on the child and (reaction) on the parent,
  // and its energy V(deflection) = -integral of the elastic torque from 0
  void build_torsional_spring(const TorsionalSpringSpec& ts) {
    std::string what = fmt::format("torsional_spring '{}'", ts.name);
    auto j = joint_axes_.find(ts.joint);
    if (j == joint_axes_.end())
      throw ModelError(ts.loc, fmt::format("{}: '{}' is not a pin or compliant joint", what, ts.joint));
    const JointAxis& axis = j->second;
    ex deflection = axis.angle - parse(ts.rest_angle, kStatic, what + " rest_angle");
    ex rate = 0;  // d(angle)/dt = sum of d(angle)/dq q' + d(angle)/dt
    for (size_t i = 0; i < sys_.q.size(); ++i) rate += axis.angle.diff(sys_.q[i]) * sys_.qdot[i];
    rate += axis.angle.diff(sys_.t);
    realsymbol d("deflection");
    ex elastic, energy;
    if (!ts.stiffness.text.empty()) {
      ex k = parse(ts.stiffness, kStatic, what + " stiffness");
      elastic = -k * d;
      energy = k * d * d / 2;
    } else {
      elastic = parse_with(ts.elastic_torque, kGeometry, what + " elastic_torque", "deflection", d);
      energy = ts.energy.text.empty() ? torsional_energy(elastic, d, ts, what)
                                      : checked_energy(ts, elastic, d, what);
    }
    ex damping = parse(ts.damping, kLoad, what + " damping");
    Vec3 torque{0, 0, 0};
    torque[axis.axis] = elastic.subs(d == deflection) - damping * rate;
    sys_.torques.push_back(Torque{ts.name, axis.child, axis.child, axis.parent, torque});
    sys_.torsional_springs.push_back(TorsionalSpring{ts.name, energy.subs(d == deflection)});
  }
  // V(d) = -integral_0^d tau(s) ds where GiNaC integrates it in closed form (polynomials)
  ex torsional_energy(const ex& elastic, const realsymbol& d, const TorsionalSpringSpec& ts, const std::string& what) {
    realsymbol s("s");
    ex v = GiNaC::integral(s, 0, d, -elastic.subs(d == s)).eval_integ();
    if (v.has(s) || GiNaC::is_a<GiNaC::integral>(v) || has_integral(v))
      throw ModelError(ts.elastic_torque.loc, fmt::format("{}: the energy of this elastic_torque has no closed form "
                                                          "here: give 'energy' (of deflection)", what));
    return v.expand();
  }
  static bool has_integral(const ex& e) {
    if (GiNaC::is_a<GiNaC::integral>(e)) return true;
    for (size_t i = 0; i < e.nops(); ++i)
      if (has_integral(e.op(i))) return true;
    return false;
  }
  // a given energy must be the elastic torque's potential: dV/d(deflection) = -tau, checked at sample
  // deflections and the parameters' defaults
  ex checked_energy(const TorsionalSpringSpec& ts, const ex& elastic, const realsymbol& d, const std::string& what) {
    ex v = parse_with(ts.energy, kStatic, what + " energy", "deflection", d);
    ex residual = v.diff(d) + elastic;
    GiNaC::exmap at;
    for (size_t i = 0; i < sys_.p.size(); ++i) at[sys_.p[i]] = sys_.p_defaults[i];
    for (double x : {-0.7, -0.1, 0.05, 0.3, 1.1}) {
      at[d] = x;
      ex r = residual.subs(at).evalf(), scale = GiNaC::abs(elastic.subs(at)).evalf() + 1;
      bool small = GiNaC::is_a<GiNaC::numeric>(r) && GiNaC::is_a<GiNaC::numeric>(scale) &&
                   std::abs(GiNaC::ex_to<GiNaC::numeric>(r).to_double()) <=
                       1e-9 * GiNaC::ex_to<GiNaC::numeric>(scale).to_double();
      if (!small)
        throw ModelError(ts.energy.loc, fmt::format("{}: 'energy' is not the potential of 'elastic_torque' "
                                                    "(d energy / d deflection + elastic_torque = {} at deflection {})",
                                                    what, print(r), x));
    }
    v = v - v.subs(d == 0);
    return v;
  }
  // parse with one extra name bound to a symbol (e.g. `deflection`)
  ex parse_with(const ExprText& x, unsigned allowed, const std::string& what, const std::string& name, const ex& value) {
    table_[name] = value;
    dep_of_[name] = kParam;
    ex e;
    try {
      e = parse(x, allowed, what);
    } catch (...) {
      table_.erase(name);
      dep_of_.erase(name);
      throw;
    }
    table_.erase(name);
    dep_of_.erase(name);
    return e;
  }

  // ---- outputs -------------------------------------------------------------------------------
  void build_outputs() {
    using K = Output::Kind;
    static const std::map<std::string, K> kinds = {
        {"position", K::point_position}, {"velocity", K::point_velocity},
        {"acceleration", K::point_acceleration}, {"angular_velocity", K::angular_velocity},
        {"mass_centre_position", K::com_position}, {"mass_centre_velocity", K::com_velocity},
        {"mass_centre_acceleration", K::com_acceleration}, {"linear_momentum", K::linear_momentum},
        {"angular_momentum", K::angular_momentum}, {"kinetic_energy", K::kinetic_energy},
        {"gravity_energy", K::gravity_energy}, {"elastic_energy", K::elastic_energy}};
    table_["kinetic_energy"] = sys_.kinetic_energy;
    dep_of_["kinetic_energy"] = kU;
    table_["gravity_energy"] = sys_.gravity_energy;
    dep_of_["gravity_energy"] = kQ;
    table_["elastic_energy"] = sys_.elastic_energy;
    dep_of_["elastic_energy"] = kQ;
    std::set<std::string> names;
    auto add = [&](Output o, const SourceLoc& loc) {
      if (!names.insert(o.name).second) throw ModelError(loc, fmt::format("duplicate output name '{}'", o.name));
      sys_.outputs.push_back(o);
    };
    // variables marked output come first; their names are already declared
    for (const auto& [name, e] : variable_outputs_) {
      Output o;
      o.name = name;
      o.expr = e;
      o.sym = realsymbol(name + "_output");
      names.insert(name);
      sys_.outputs.push_back(o);
    }
    names_declared_ = sys_.outputs.size();
    for (const auto& o : spec_.outputs)
      attempt(o.name, [&] {
        std::string what = fmt::format("output '{}'", o.name);
        // an energy output may carry its quantity's name
        if (o.name != o.quantity || (o.name != "kinetic_energy" && o.name != "gravity_energy" && o.name != "elastic_energy"))
          check_identifier(o.name, o.loc, "output");
        if (!o.quantity.empty()) {
          auto k = kinds.find(o.quantity);
          if (k == kinds.end())
            throw ModelError(o.loc, fmt::format("{}: unknown quantity '{}'", what, o.quantity));
          Output base;
          base.kind = k->second;
          base.frame = frame_ref(o.frame, o.at("frame"), what);
          bool needs_point = k->second == K::point_position || k->second == K::point_velocity ||
                             k->second == K::point_acceleration;
          if (needs_point) {
            if (o.point.empty()) throw ModelError(o.loc, fmt::format("{}: '{}' needs a 'point'", what, o.quantity));
            base.point = resolve_point_or_origin(o.point, o.at("point"));
          }
          if (k->second == K::angular_velocity) {
            if (o.body.empty()) throw ModelError(o.loc, fmt::format("{}: 'angular_velocity' needs a 'body'", what));
            base.frame_of = frame_ref(o.body, o.at("body"), what);
          }
          base.bodies = selected_bodies(o, what);
          if (k->second == K::angular_momentum && !o.point.empty())
            base.about = resolve_point_or_origin(o.point, o.at("point"));
          if (k->second == K::kinetic_energy || k->second == K::gravity_energy || k->second == K::elastic_energy) {
            base.name = o.name;
            add(base, o.loc);
          } else {
            for (char c : o.components) {
              Output oc = base;
              oc.name = fmt::format("{}_{}", o.name, c);
              oc.component = c - 'x';
              add(oc, o.loc);
            }
          }
        } else {
          Output e;
          e.name = o.name;
          e.expr = parse(o.expr, kAny, what);
          add(e, o.loc);
        }
        // later outputs may use this one by name
        for (size_t i = names_declared_; i < sys_.outputs.size(); ++i) {
          sys_.outputs[i].sym = realsymbol(sys_.outputs[i].name);
          declare_symbol(sys_.outputs[i].name, o.loc, "output", kOutput, sys_.outputs[i].sym, true);
        }
        names_declared_ = sys_.outputs.size();
      });
  }

  // the bodies an output sums over: `body`, `bodies`, or `subtree` (the body and every body whose
  // frame descends from its frame); empty for all bodies
  std::vector<int> selected_bodies(const OutputSpec& o, const std::string& what) {
    std::vector<std::string> names = o.bodies;
    if (!o.body.empty() && o.quantity != "angular_velocity") names = {o.body};
    std::vector<int> out;
    for (const auto& n : names) {
      const SourceLoc& where = o.at(o.bodies.empty() ? "body" : "bodies");
      if (!body_index_.count(n)) unknown_name(n, where, fmt::format("{}: unknown body '{}'", what, n));
      if (std::find(out.begin(), out.end(), body_index_[n]) != out.end())
        throw ModelError(where, fmt::format("{}: body '{}' listed twice", what, n));
      out.push_back(body_index_[n]);
    }
    if (!o.subtree.empty()) {
      if (!body_index_.count(o.subtree))
        unknown_name(o.subtree, o.at("subtree"), fmt::format("{}: unknown body '{}'", what, o.subtree));
      int root = sys_.bodies[body_index_[o.subtree]].frame;
      for (size_t b = 0; b < sys_.bodies.size(); ++b) {
        int f = sys_.bodies[b].frame;
        while (f >= 0 && f != root) f = sys_.frames[f].parent;
        if (f == root) out.push_back(static_cast<int>(b));
      }
    }
    return out;
  }

  // elastic_energy is k stretch^2 / 2 only for a constant stiffness and rest length
  void check_elastic_energy_defined() {
    bool used = false;
    for (const Output& o : sys_.outputs) used = used || o.kind == Output::Kind::elastic_energy || o.expr.has(sys_.elastic_energy);
    if (!used) return;
    for (size_t i = 0; i < sys_.springs.size(); ++i) {
      const Spring& sp = sys_.springs[i];
      if (!is_static(sp.stiffness) || !is_static(sp.rest_length))
        throw ModelError(spec_.springs[i].loc, fmt::format("spring '{}': elastic_energy needs a stiffness and rest "
                                                           "length of parameters only", sp.name));
    }
  }
  bool is_static(const ex& e) const {
    if (e.has(sys_.t)) return false;
    for (const auto* v : {&sys_.q, &sys_.u, &sys_.r})
      for (const auto& x : *v)
        if (e.has(x)) return false;
    return true;
  }

  void build_output_groups() {
    std::map<std::string, int> index;
    for (size_t i = 0; i < sys_.outputs.size(); ++i) index[sys_.outputs[i].name] = static_cast<int>(i);
    std::set<std::string> groups;
    for (const auto& g : spec_.output_groups)
      attempt(g.name, [&] {
        check_identifier(g.name, g.loc, "output_group");
        if (!groups.insert(g.name).second) throw ModelError(g.loc, fmt::format("duplicate output_group '{}'", g.name));
        OutputGroup og;
        og.name = g.name;
        std::set<std::string> seen;
        for (const auto& n : g.outputs) {
          auto it = index.find(n);
          if (it == index.end())
            throw ModelError(g.loc, fmt::format("output_group '{}': no output '{}' (components are named like 'p_x')",
                                                g.name, n));
          if (!seen.insert(n).second)
            throw ModelError(g.loc, fmt::format("output_group '{}': output '{}' listed twice", g.name, n));
          og.outputs.push_back(it->second);
        }
        sys_.output_groups.push_back(og);
      });
  }

  // ---- constraints ---------------------------------------------------------------------------
  int speed_index(const std::string& name, const SourceLoc& loc, const std::string& what) {
    for (size_t i = 0; i < sys_.u.size(); ++i)
      if (sys_.u_names[i] == name) return static_cast<int>(i);
    unknown_name(name, loc, fmt::format("{}: '{}' is not a speed", what, name));
  }
  void build_constraint(const ConstraintSpec& c) {
    std::string what = fmt::format("constraint '{}'", c.name);
    Constraint k;
    k.name = c.name;
    k.loc = c.loc;
    k.stabilisation = c.stabilisation;
    if (!c.coordinate.empty()) {
      auto q = q_index_.find(c.coordinate);
      if (q == q_index_.end())
        unknown_name(c.coordinate, c.at("coordinate"), fmt::format("{}: '{}' is not a coordinate", what, c.coordinate));
      k.coordinate = q->second;
    }
    for (const auto& u : c.speeds) k.speeds.push_back(speed_index(u, c.at("speeds"), what));
    if (c.type == "configuration") {
      k.kind = Constraint::Kind::configuration;
      k.expr = parse(c.expr, kGeometry, what);
      if (!k.expr.has(sys_.q[k.coordinate]))
        throw ModelError(c.at("coordinate"), fmt::format("{}: the expression does not depend on '{}'", what, c.coordinate));
      if (k.speeds.empty()) k.speeds.push_back(speed_index(spec_.coordinates[coordinate_spec_index(c.coordinate)].speed,
                                                           c.at("coordinate"), what));
    } else if (c.type == "motion") {
      k.kind = Constraint::Kind::motion;
      k.expr = parse(c.expr, kKinematic, what);
      for (const auto& u : sys_.u)
        for (const auto& v : sys_.u)
          if (k.expr.diff(u).has(v))
            throw ModelError(c.expr.loc, fmt::format("{}: the expression is not linear in the speeds ('{}')", what,
                                                     u.get_name()));
    } else {
      k.kind = Constraint::Kind::rolling;
      auto b = body_index_.find(c.body);
      if (b == body_index_.end()) unknown_name(c.body, c.at("body"), fmt::format("{}: unknown body '{}'", what, c.body));
      k.body = b->second;
      k.centre = c.centre.empty() ? sys_.bodies[k.body].mass_centre : resolve_point_or_origin(c.centre, c.at("centre"));
      k.axis = c.axis - 'x';
      k.radius = parse(c.radius, kStatic, what + " radius");
      k.normal_sign = c.normal[0] == '-' ? -1 : 1;
      k.normal_axis = c.normal.back() - 'x';
    }
    sys_.constraints.push_back(k);
  }
  size_t coordinate_spec_index(const std::string& name) const {
    for (size_t i = 0; i < spec_.coordinates.size(); ++i)
      if (spec_.coordinates[i].name == name) return i;
    return 0;
  }
  // every dependent speed is named once, and some speed stays independent
  void check_dependent_speeds() {
    std::map<int, std::string> owner;
    for (const auto& c : sys_.constraints)
      for (int u : c.speeds)
        if (!owner.emplace(u, c.name).second)
          throw ModelError(c.loc, fmt::format("constraint '{}': the speed '{}' is already the dependent speed of "
                                              "constraint '{}'", c.name, sys_.u_names[u], owner[u]));
    if (!owner.empty() && owner.size() == sys_.u.size())
      throw ModelError(sys_.constraints.back().loc, "the constraints leave no independent speed");
  }

  int resolve_point_or_origin(const std::string& name, const SourceLoc& loc) {
    if (point_spec_.count(name)) return resolve_point(name, loc);
    if (body_index_.count(name)) return sys_.bodies[body_index_[name]].mass_centre;  // a body: its mass centre
    if (name == spec_.newtonian) return 0;                                            // its origin
    unknown_name(name, loc, fmt::format("unknown point or body '{}'", name));
  }

  void check_coordinates_used() {
    std::vector<ex> all;
    for (const auto& f : sys_.frames)
      for (const auto& r : f.rotations) all.push_back(r.angle);
    for (const auto& p : sys_.points)
      for (const auto& c : p.s) all.push_back(c);
    for (size_t i = 0; i < sys_.q.size(); ++i) {
      bool used = false;
      for (const auto& e : all) used = used || e.has(sys_.q[i]);
      if (!used)
        throw ModelError(scalar_loc_[sys_.q_names[i]],
                         fmt::format("coordinate '{}' is not used by any joint, frame or point", sys_.q_names[i]));
    }
  }


  const ModelSpec& spec_;
  System sys_;
  GiNaC::symtab table_;
  std::map<std::string, unsigned> dep_of_;
  std::map<std::string, SourceLoc> scalar_loc_, place_loc_;
  std::map<std::string, int> q_index_, body_spec_, frame_spec_, point_spec_, joint_of_child_;
  std::map<std::string, int> frame_index_, point_index_, body_index_;
  std::map<std::string, double> fixed_value_;
  std::set<std::string> visiting_;
  std::vector<std::pair<std::string, ex>> variable_outputs_;
  std::vector<ModelError> errors_;  // every independent error, in the order found
  std::set<std::string> failed_;    // names whose element failed
  struct JointAxis {
    int parent, child, axis;
    ex angle;
  };
  std::map<std::string, JointAxis> joint_axes_;  // pin and compliant joints
  size_t names_declared_ = 0;
};

}  // namespace

System build_system(const ModelSpec& spec) { return Builder(spec).build(); }

}  // namespace kanegen::gen
