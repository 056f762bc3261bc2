// kanegen biomech: parameter files (toml++), errors as "file:line:col: what"
#include "kanegen/biomech/data.h"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

namespace kanegen::biomech {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxGenerators = 64;  // matches generators.cpp scratch arrays

[[noreturn]] void fail(const std::string& file, const toml::source_region& at, const std::string& what) {
  throw BiomechDataError(fmt::format("{}:{}:{}: {}", file, at.begin.line, at.begin.column, what));
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw BiomechDataError(fmt::format("{}:0:0: cannot open the file", path));
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

toml::table parse(const std::string& text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    fail(name, e.source(), fmt::format("TOML syntax error: {}", e.description()));
  }
}

// a table's fields, read with their locations; unknown keys are errors (typos must not pass silently)
class Fields {
 public:
  Fields(const toml::table& t, std::string file, std::string where) : t_(t), file_(std::move(file)), where_(std::move(where)) {}

  void only(std::initializer_list<const char*> keys) const {
    for (const auto& [k, v] : t_) {
      bool ok = false;
      for (const char* a : keys) ok = ok || k.str() == a;
      if (!ok) fail(file_, k.source(), fmt::format("{}: unknown key '{}'", where_, std::string(k.str())));
    }
  }
  const toml::node* node(const char* key) const { return t_.get(key); }
  bool has(const char* key) const { return t_.contains(key); }

  double number(const char* key) const {
    const toml::node* n = t_.get(key);
    if (!n) fail(file_, t_.source(), fmt::format("{}: missing '{}'", where_, key));
    return number_of(*n, key);
  }
  double number_or(const char* key, double dflt) const { return has(key) ? number(key) : dflt; }
  double number_of(const toml::node& n, const char* key) const {
    if (auto v = n.value<double>()) {
      if (!std::isfinite(*v)) fail(file_, n.source(), fmt::format("{}: '{}' must be finite", where_, key));
      return *v;
    }
    fail(file_, n.source(), fmt::format("{}: '{}' must be a number", where_, key));
  }
  std::string string(const char* key) const {
    const toml::node* n = t_.get(key);
    if (!n) fail(file_, t_.source(), fmt::format("{}: missing '{}'", where_, key));
    if (auto v = n->value<std::string>()) return *v;
    fail(file_, n->source(), fmt::format("{}: '{}' must be a string", where_, key));
  }
  bool boolean_or(const char* key, bool dflt) const {
    const toml::node* n = t_.get(key);
    if (!n) return dflt;
    if (auto v = n->value<bool>()) return *v;
    fail(file_, n->source(), fmt::format("{}: '{}' must be true or false", where_, key));
  }
  const toml::table& table(const char* key) const {
    const toml::node* n = t_.get(key);
    if (!n) fail(file_, t_.source(), fmt::format("{}: missing table '{}'", where_, key));
    if (!n->is_table()) fail(file_, n->source(), fmt::format("{}: '{}' must be a table", where_, key));
    return *n->as_table();
  }
  [[noreturn]] void error(const char* key, const std::string& what) const {
    const toml::node* n = t_.get(key);
    fail(file_, n ? n->source() : t_.source(), fmt::format("{}: {}", where_, what));
  }
  const std::string& file() const { return file_; }
  const toml::table& raw() const { return t_; }

 private:
  const toml::table& t_;
  std::string file_;
  std::string where_;
};

void check_format(const toml::table& root, const std::string& file, const char* expected) {
  const toml::node* n = root.get("format");
  if (!n) fail(file, root.source(), fmt::format("missing 'format = \"{}\"'", expected));
  auto v = n->value<std::string>();
  if (!v || *v != expected) fail(file, n->source(), fmt::format("'format' must be \"{}\"", expected));
}

Joint joint_of(const Fields& f) {
  const std::string j = f.string("joint");
  for (int i = 0; i < kJointCount; ++i)
    if (j == joint_name(static_cast<Joint>(i))) return static_cast<Joint>(i);
  f.error("joint", fmt::format("unknown joint '{}' (mtp, ankle, knee, hip, shoulder, elbow)", j));
}

GeneratorAngle angle_of(const toml::table& t, const std::string& file, const std::string& where) {
  Fields f(t, file, where);
  f.only({"joint", "offset", "gain", "name"});
  GeneratorAngle a;
  a.joint = joint_of(f);
  // offset: a number (rad) or "0", "pi", "2pi"
  const toml::node* off = f.node("offset");
  if (!off) f.error("offset", "missing 'offset'");
  if (auto s = off->value<std::string>()) {
    if (*s == "0") a.offset = 0.0;
    else if (*s == "pi") a.offset = kPi;
    else if (*s == "2pi") a.offset = 2.0 * kPi;
    else f.error("offset", fmt::format("offset '{}' must be a number (rad) or \"0\", \"pi\", \"2pi\"", *s));
  } else {
    a.offset = f.number_of(*off, "offset");
  }
  a.gain = f.number("gain");
  if (a.gain != 1.0 && a.gain != -1.0) f.error("gain", "gain must be +1 or -1");
  a.name = f.has("name") ? f.string("name") : std::string();
  return a;
}

TorqueGenerator generator_of(const toml::table& t, const std::string& file, std::size_t index) {
  TorqueGenerator g;
  Fields f(t, file, fmt::format("generator #{}", index + 1));
  g.name = f.string("name");
  const std::string where = fmt::format("generator '{}'", g.name);
  Fields h(t, file, where);
  const std::string kind = h.string("kind");
  if (kind == "monoarticular_king2006") g.kind = GeneratorKind::monoarticular_king2006;
  else if (kind == "biarticular_lewis2011") g.kind = GeneratorKind::biarticular_lewis2011;
  else if (kind == "mtp_allen2010") g.kind = GeneratorKind::mtp_allen2010;
  else h.error("kind", fmt::format("unknown kind '{}' (monoarticular_king2006, biarticular_lewis2011, mtp_allen2010)", kind));

  // allowed keys depend on the kind
  if (g.kind == GeneratorKind::mtp_allen2010)
    h.only({"name", "kind", "source", "angle", "tmax", "t0", "omega_max", "omega_c", "a_min", "m", "omega_1",
            "slope_ratio", "sec_stiffness"});
  else if (g.kind == GeneratorKind::monoarticular_king2006)
    h.only({"name", "kind", "source", "angle", "tmax", "t0", "omega_max", "omega_c", "k2", "theta_opt", "a_min",
            "m", "omega_1", "slope_ratio", "sec_stiffness"});
  else
    h.only({"name", "kind", "source", "angle", "secondary", "secondary_torque", "r", "tmax", "t0", "omega_max",
            "omega_c", "k2", "theta_opt", "a_min", "m", "omega_1", "slope_ratio", "sec_stiffness"});

  // Table 5.5 angles
  g.primary = angle_of(h.table("angle"), file, where + " angle");
  if (g.kind == GeneratorKind::biarticular_lewis2011) {
    g.secondary = angle_of(h.table("secondary"), file, where + " secondary");
    if (g.secondary.joint == g.primary.joint) h.error("secondary", "the secondary joint must differ from the primary");
    g.r = h.number("r");
    if (!(g.r > 0)) h.error("r", "r (moment-arm ratio) must be > 0");
    g.secondary_torque = h.boolean_or("secondary_torque", false);
  }

  // torque-velocity (and torque-angle) parameters; tmax defaults to 1.4 t0 (eq 5.21)
  TorqueVelocityParams tv;
  tv.t0_nm = h.number("t0");
  tv.tmax_nm = h.number_or("tmax", 1.4 * tv.t0_nm);
  tv.omega_max = h.number("omega_max");
  tv.omega_c = h.number("omega_c");
  tv.a_min = h.number("a_min");
  tv.m = h.number("m");
  tv.omega_1 = h.number("omega_1");
  tv.slope_ratio = h.number_or("slope_ratio", 4.3);
  TorqueAngleParams ta;
  if (g.kind != GeneratorKind::mtp_allen2010) {
    ta.k2 = h.number("k2");
    ta.theta_opt = h.number("theta_opt");
  }
  g.sec_stiffness = h.number("sec_stiffness");
  if (!(g.sec_stiffness > 0)) h.error("sec_stiffness", "sec_stiffness must be > 0");
  // validation of the set itself is the torque functions' (message names the generator)
  try {
    g.f = make_torque_generator_king2006(tv, ta, where);
  } catch (const std::invalid_argument& e) {
    fail(file, t.source(), e.what());
  }
  g.inverse = make_tetanic_inverse(g.f.tv);
  return g;
}

}  // namespace

GeneratorSet parse_torque_generators(const std::string& text, const std::string& name) {
  toml::table root = parse(text, name);
  check_format(root, name, "kanegen.biomech.torque_generators/1");
  Fields top(root, name, "file");
  top.only({"format", "bilateral_factor", "generator"});
  const toml::node* arr = root.get("generator");
  if (!arr || !arr->is_array_of_tables()) fail(name, root.source(), "missing [[generator]] tables");
  GeneratorSet set;
  set.bilateral_factor = top.number_or("bilateral_factor", 1.0);
  if (!(set.bilateral_factor > 0) || !std::isfinite(set.bilateral_factor))
    top.error("bilateral_factor", "bilateral_factor must be a finite number > 0");
  const toml::array& a = *arr->as_array();
  if (a.size() > kMaxGenerators) fail(name, arr->source(), fmt::format("at most {} generators", kMaxGenerators));
  set.generators.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    TorqueGenerator g = generator_of(*a[i].as_table(), name, i);
    for (const TorqueGenerator& o : set.generators)
      if (o.name == g.name) fail(name, a[i].source(), fmt::format("generator '{}' appears twice", g.name));
    set.generators.push_back(std::move(g));
  }
  return set;
}

GeneratorSet load_torque_generators(const std::string& path) { return parse_torque_generators(read_file(path), path); }

ActivationSet parse_activations(const std::string& text, const std::string& name, const GeneratorSet& set) {
  toml::table root = parse(text, name);
  check_format(root, name, "kanegen.biomech.activations/1");
  Fields top(root, name, "file");
  top.only({"format", "activation"});
  const toml::table& acts = top.table("activation");
  // every entry must name a generator
  for (const auto& [k, v] : acts) {
    bool known = false;
    for (const TorqueGenerator& g : set.generators) known = known || g.name == k.str();
    if (!known) fail(name, k.source(), fmt::format("activation '{}': no torque generator of that name", std::string(k.str())));
    if (!v.is_table()) fail(name, v.source(), fmt::format("activation '{}' must be a table", std::string(k.str())));
  }
  ActivationSet out;
  out.profiles.reserve(set.generators.size());
  out.placeholder.reserve(set.generators.size());
  for (const TorqueGenerator& g : set.generators) {
    const toml::node* n = acts.get(g.name);
    if (!n) fail(name, acts.source(), fmt::format("no activation for generator '{}'", g.name));
    Fields f(*n->as_table(), name, fmt::format("activation '{}'", g.name));
    f.only({"a0", "a1", "a2", "ts1", "tr1", "tp", "tr2", "placeholder"});
    try {
      out.profiles.push_back(make_activation_yeadon_hiley2000(f.number("a0"), f.number("a1"), f.number("a2"),
                                                              f.number("ts1"), f.number("tr1"), f.number("tp"),
                                                              f.number("tr2"), fmt::format("activation '{}'", g.name)));
    } catch (const std::invalid_argument& e) {
      fail(name, n->source(), e.what());
    }
    out.placeholder.push_back(f.boolean_or("placeholder", false));
  }
  return out;
}

ActivationSet load_activations(const std::string& path, const GeneratorSet& set) {
  return parse_activations(read_file(path), path, set);
}

namespace {
ContactVertical vertical_of(const Fields& top, const char* key) {
  Fields f(top.table(key), top.file(), fmt::format("[{}]", key));
  f.only({"k1", "k2", "c"});
  ContactVertical v{f.number("k1"), f.number("k2"), f.number("c")};
  if (v.k1 < 0 || v.k2 < 0 || v.c < 0) f.error("k1", "stiffness and damping must be >= 0");
  return v;
}
}  // namespace

FootContactParams parse_ground_contact(const std::string& text, const std::string& name) {
  toml::table root = parse(text, name);
  check_format(root, name, "kanegen.biomech.ground_contact/1");
  Fields top(root, name, "file");
  top.only({"format", "toe_mtp", "heel", "horizontal", "options"});
  FootContactParams p;
  p.toe_mtp = vertical_of(top, "toe_mtp");
  p.heel = vertical_of(top, "heel");
  ContactVertical hz = vertical_of(top, "horizontal");
  p.horizontal = ContactHorizontal{hz.k1, hz.k2, hz.c};
  // formulation options (defaults as in ContactOptions)
  if (top.has("options")) {
    Fields o(top.table("options"), name, "[options]");
    o.only({"nonlinear", "damping", "clamp_vertical_nonnegative", "clamp_smoothing_N", "reanchor_each_touch"});
    if (o.has("nonlinear")) {
      const std::string s = o.string("nonlinear");
      if (s == "x_abs_x") p.options.nonlinear = NonlinearTerm::x_abs_x;
      else if (s == "x_squared") p.options.nonlinear = NonlinearTerm::x_squared;
      else if (s == "x_cubed") p.options.nonlinear = NonlinearTerm::x_cubed;
      else o.error("nonlinear", fmt::format("unknown nonlinear '{}' (x_abs_x, x_squared, x_cubed)", s));
    }
    if (o.has("damping")) {
      const std::string s = o.string("damping");
      if (s == "text") p.options.damping = DampingSign::text;
      else if (s == "listing") p.options.damping = DampingSign::listing;
      else o.error("damping", fmt::format("unknown damping '{}' (text, listing)", s));
    }
    p.options.clamp_vertical_nonnegative = o.boolean_or("clamp_vertical_nonnegative", true);
    if (o.has("clamp_smoothing_N")) {
      p.options.clamp_smoothing_N = o.number("clamp_smoothing_N");
      if (!(p.options.clamp_smoothing_N >= 0)) o.error("clamp_smoothing_N", "must be >= 0 (N)");
    }
    p.reanchor_each_touch = o.boolean_or("reanchor_each_touch", false);
  }
  return p;
}

FootContactParams load_ground_contact(const std::string& path) { return parse_ground_contact(read_file(path), path); }

}  // namespace kanegen::biomech
