// kanegen simulate: a scenario tree resolved against a model into index tables (simulation.h);
// the schema is docs/scenario-format.md.
#include <algorithm>
#include <cmath>

#include "kanegen/simulate/simulation.h"
#include "kanegen/simulate/table_reader.h"

namespace kanegen::simulate {
namespace {

using detail::fail;
using detail::model_index;
using detail::Table;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

class Resolver {
 public:
  Resolver(const ScenarioFile& f, const Model& m, Simulation& s) : file_(f), m_(m), s_(s) {}

  void run() {
    const Table root(file_.root(), "scenario");
    root.only({"description", "model", "joint", "ground", "contact_group", "contact", "actuators", "actuator",
               "activation", "passive", "initial", "integrator", "events", "jump", "output", "metric"});
    model(root.table("model"));
    if (const Value* j = root.get("joint")) joints(*j);
    if (root.has("ground")) ground_options(root.table("ground"));
    if (root.has("contact")) contacts(root);
    else if (root.has("contact_group")) fail(root.need("contact_group").at, "[contact_group] without [[contact]] elements");
    actuators(root);
    if (const Value* p = root.get("passive")) passive(*p);
    if (root.has("integrator")) integrator(root.table("integrator"));
    if (root.has("events")) events(root.table("events"));
    if (root.has("initial")) initial(root.table("initial"));
    if (root.has("jump")) jump(root.table("jump"));
    if (root.has("output")) output(root.table("output"));
    if (const Value* mt = root.get("metric")) metrics(*mt);
  }

 private:
  // ---- names ----
  int output(const std::string& n, const Location& at) const { return model_index(m_, m_.output_names(), n, "output", at); }
  int input(const std::string& n, const Location& at) const { return model_index(m_, m_.input_names(), n, "input", at); }
  int coordinate(const std::string& n, const Location& at) const { return model_index(m_, m_.q_names(), n, "coordinate", at); }
  int speed(const std::string& n, const Location& at) const { return model_index(m_, m_.u_names(), n, "speed", at); }
  int joint(const std::string& n, const Location& at) const {
    for (std::size_t i = 0; i < s_.joints.size(); ++i)
      if (s_.joints[i].name == n) return static_cast<int>(i);
    fail(at, fmt::format("no [[joint]] named '{}'", n));
  }
  int contact(const std::string& n, const Location& at) const {
    for (std::size_t i = 0; i < s_.contacts.size(); ++i)
      if (s_.contacts[i].name == n) return static_cast<int>(i);
    fail(at, fmt::format("no [[contact]] named '{}'", n));
  }
  // a list of entries that must be tables with a unique `name`
  static const std::vector<Value>& entries(const Value& v, const char* kind) {
    if (!v.is_array()) fail(v.at, fmt::format("'{}' must be an array of tables ([[{}]])", kind, kind));
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      if (!v.items[i].is_table() || v.items[i].entry_name().empty())
        fail(v.items[i].at, fmt::format("[[{}]] #{} needs a name", kind, i + 1));
      for (std::size_t j = 0; j < i; ++j)
        if (v.items[j].entry_name() == v.items[i].entry_name())
          fail(v.items[i].at, fmt::format("[[{}]] '{}' appears twice", kind, v.items[i].entry_name()));
    }
    return v.items;
  }
  // an input may be driven by one element only
  void drive(int input_index, const Location& at, const std::string& by) {
    for (const auto& [i, who] : driven_)
      if (i == input_index)
        fail(at, fmt::format("input '{}' is driven twice (by {} and by {})", m_.input_names()[i], who, by));
    driven_.emplace_back(input_index, by);
  }

  // ---- model ----
  void model(const Table& t) {
    s_.p = m_.default_parameters();
    for (const auto& [k, v] : t.value().fields) {
      if (k == "file") continue;
      const int i = model_index(m_, m_.parameter_names(), k, "parameter", v.at);
      s_.p[i] = t.number_of(v, k.c_str());
    }
  }

  // ---- joints ----
  void joints(const Value& v) {
    for (const Value& e : entries(v, "joint")) {
      Table t(e, fmt::format("joint '{}'", e.entry_name()));
      t.only({"name", "coordinate", "speed", "torque", "sign", "offset_rad", "range_deg"});
      JointSpec j;
      j.name = e.entry_name();
      j.q = coordinate(t.string("coordinate"), t.need("coordinate").at);
      j.u = speed(t.string("speed"), t.need("speed").at);
      if (t.has("torque")) {
        j.torque = input(t.string("torque"), t.need("torque").at);
        drive(j.torque, t.need("torque").at, t.where());
      }
      j.sign = t.number_or("sign", 1.0);
      if (j.sign != 1.0 && j.sign != -1.0) t.error("sign", "sign must be +1 or -1");
      j.offset = t.number_or("offset_rad", 0.0);
      if (t.has("range_deg")) {
        const std::vector<double> r = t.numbers("range_deg");
        if (r.size() != 2 || !(r[0] < r[1])) t.error("range_deg", "range_deg must be [lower, upper] (deg)");
        j.range_lo = r[0] * kDeg;
        j.range_hi = r[1] * kDeg;
      }
      s_.joints.push_back(j);
    }
  }

  // ---- contact ----
  biomech::ContactVertical group(const Table& groups, const Table& element, const char* key) const {
    const std::string g = element.string(key);
    const Value* gv = groups.get(g.c_str());
    if (!gv) element.error(key, fmt::format("no [contact_group.{}]", g));
    Table t(*gv, fmt::format("contact_group '{}'", g));
    t.only({"k1", "k2", "c"});
    biomech::ContactVertical c{t.number("k1"), t.number("k2"), t.number("c")};
    if (c.k1 < 0 || c.k2 < 0 || c.c < 0) t.error("k1", "stiffness and damping must be >= 0");
    return c;
  }

  void ground_options(const Table& g) {
    g.only({"law", "enabled", "nonlinear", "damping", "clamp_vertical_nonnegative", "clamp_smoothing_N",
            "reanchor_each_touch", "horizontal"});
    if (g.string_or("law", "mcerlain_naylor2017") != "mcerlain_naylor2017")
      g.error("law", "unknown contact law (mcerlain_naylor2017)");
    GroundSpec& gs = s_.ground;
    gs.enabled = g.boolean_or("enabled", true);
    const std::string nl = g.string_or("nonlinear", "x_abs_x");
    if (nl == "x_abs_x") gs.options.nonlinear = biomech::NonlinearTerm::x_abs_x;
    else if (nl == "x_squared") gs.options.nonlinear = biomech::NonlinearTerm::x_squared;
    else if (nl == "x_cubed") gs.options.nonlinear = biomech::NonlinearTerm::x_cubed;
    else g.error("nonlinear", fmt::format("unknown nonlinear '{}' (x_abs_x, x_squared, x_cubed)", nl));
    const std::string d = g.string_or("damping", "text");
    if (d == "text") gs.options.damping = biomech::DampingSign::text;
    else if (d == "listing") gs.options.damping = biomech::DampingSign::listing;
    else g.error("damping", fmt::format("unknown damping '{}' (text, listing)", d));
    gs.options.clamp_vertical_nonnegative = g.boolean_or("clamp_vertical_nonnegative", true);
    gs.options.clamp_smoothing_N = g.number_or("clamp_smoothing_N", 0.0);
    if (!(gs.options.clamp_smoothing_N >= 0)) g.error("clamp_smoothing_N", "must be >= 0 (N)");
    gs.reanchor_each_touch = g.boolean_or("reanchor_each_touch", false);
  }

  void contacts(const Table& root) {
    const Table g = root.table("ground");
    const Table groups = root.table("contact_group");
    for (const Value& e : entries(root.need("contact"), "contact")) {
      Table t(e, fmt::format("contact '{}'", e.entry_name()));
      t.only({"name", "position", "velocity", "force", "vertical", "horizontal"});
      ContactElement c;
      c.name = e.entry_name();
      const auto pos = t.strings("position"), vel = t.strings("velocity"), force = t.strings("force");
      if (pos.size() != 2) t.error("position", "position: two outputs, horizontal and vertical");
      if (vel.size() != 2) t.error("velocity", "velocity: two outputs, horizontal and vertical");
      if (force.size() != 2) t.error("force", "force: two inputs, horizontal and vertical");
      for (int k = 0; k < 2; ++k) {
        c.outputs[k] = output(pos[k], t.need("position").at);
        c.outputs[2 + k] = output(vel[k], t.need("velocity").at);
      }
      c.force_horizontal = input(force[0], t.need("force").at);
      c.force_vertical = input(force[1], t.need("force").at);
      drive(c.force_horizontal, t.need("force").at, t.where());
      drive(c.force_vertical, t.need("force").at, t.where());
      c.vertical = group(groups, t, "vertical");
      if (t.has("horizontal")) {
        const biomech::ContactVertical h = group(groups, t, "horizontal");
        c.horizontal = {h.k1, h.k2, h.c};
      } else {
        const biomech::ContactVertical h = group(groups, g, "horizontal");
        c.horizontal = {h.k1, h.k2, h.c};
      }
      s_.contacts.push_back(c);
    }
    contact_output_group();
  }

  // the smallest model output group holding every contact output: the right-hand side evaluates
  // only it
  void contact_output_group() {
    int best = -1, best_n = 0;
    for (int g = 0; g < m_.abi().n_output_groups; ++g) {
      const kanegen_output_group& grp = m_.output_group(g);
      bool all = true;
      for (const ContactElement& c : s_.contacts)
        for (int o : c.outputs) all = all && std::find(grp.outputs, grp.outputs + grp.n, o) != grp.outputs + grp.n;
      if (all && (best < 0 || grp.n < best_n)) {
        best = g;
        best_n = grp.n;
      }
    }
    s_.ground.output_group = best;
  }

  // ---- actuators ----
  biomech::GeneratorAngle angle(const Value& v, const std::string& where) const {
    Table t(v, where);
    t.only({"joint", "offset", "gain", "name"});
    biomech::GeneratorAngle a;
    a.joint = joint(t.string("joint"), t.need("joint").at);
    const Value& off = t.need("offset");
    if (off.kind == Value::Kind::string) {
      if (off.string == "0") a.offset = 0.0;
      else if (off.string == "pi") a.offset = kPi;
      else if (off.string == "2pi") a.offset = 2.0 * kPi;
      else fail(off.at, fmt::format("{}: offset '{}' must be a number (rad) or \"0\", \"pi\", \"2pi\"", where, off.string));
    } else {
      a.offset = t.number_of(off, "offset");
    }
    a.gain = t.number("gain");
    if (a.gain != 1.0 && a.gain != -1.0) t.error("gain", "gain must be +1 or -1");
    a.name = t.string_or("name", "");
    return a;
  }

  biomech::TorqueGenerator generator(const Value& e) const {
    biomech::TorqueGenerator g;
    g.name = e.entry_name();
    const std::string where = fmt::format("actuator '{}'", g.name);
    Table h(e, where);
    const std::string kind = h.string("kind");
    using biomech::GeneratorKind;
    if (kind == "monoarticular_king2006") g.kind = GeneratorKind::monoarticular_king2006;
    else if (kind == "biarticular_lewis2011") g.kind = GeneratorKind::biarticular_lewis2011;
    else if (kind == "mtp_allen2010") g.kind = GeneratorKind::mtp_allen2010;
    else h.error("kind", fmt::format("unknown kind '{}' (monoarticular_king2006, biarticular_lewis2011, mtp_allen2010)", kind));
    if (g.kind == GeneratorKind::mtp_allen2010)
      h.only({"name", "kind", "source", "angle", "tmax", "t0", "omega_max", "omega_c", "a_min", "m", "omega_1",
              "slope_ratio", "sec_stiffness"});
    else if (g.kind == GeneratorKind::monoarticular_king2006)
      h.only({"name", "kind", "source", "angle", "tmax", "t0", "omega_max", "omega_c", "k2", "theta_opt", "a_min",
              "m", "omega_1", "slope_ratio", "sec_stiffness"});
    else
      h.only({"name", "kind", "source", "angle", "secondary", "secondary_torque", "r", "tmax", "t0", "omega_max",
              "omega_c", "k2", "theta_opt", "a_min", "m", "omega_1", "slope_ratio", "sec_stiffness"});
    g.primary = angle(h.need("angle"), where + " angle");
    if (g.kind == GeneratorKind::biarticular_lewis2011) {
      g.secondary = angle(h.need("secondary"), where + " secondary");
      if (g.secondary.joint == g.primary.joint) h.error("secondary", "the secondary joint must differ from the primary");
      g.r = h.number("r");
      if (!(g.r > 0)) h.error("r", "r (moment-arm ratio) must be > 0");
      g.secondary_torque = h.boolean_or("secondary_torque", false);
    }
    // torque-velocity (and torque-angle) parameters; tmax defaults to 1.4 t0 (eq 5.21)
    biomech::TorqueVelocityParams tv;
    tv.t0_nm = h.number("t0");
    tv.tmax_nm = h.number_or("tmax", 1.4 * tv.t0_nm);
    tv.omega_max = h.number("omega_max");
    tv.omega_c = h.number("omega_c");
    tv.a_min = h.number("a_min");
    tv.m = h.number("m");
    tv.omega_1 = h.number("omega_1");
    tv.slope_ratio = h.number_or("slope_ratio", 4.3);
    biomech::TorqueAngleParams ta;
    if (g.kind != GeneratorKind::mtp_allen2010) {
      ta.k2 = h.number("k2");
      ta.theta_opt = h.number("theta_opt");
    }
    g.sec_stiffness = h.number("sec_stiffness");
    if (!(g.sec_stiffness > 0)) h.error("sec_stiffness", "sec_stiffness must be > 0");
    try {
      g.f = biomech::make_torque_generator_king2006(tv, ta, where);
    } catch (const std::invalid_argument& ex) {
      fail(e.at, ex.what());
    }
    g.inverse = biomech::make_tetanic_inverse(g.f.tv);
    return g;
  }

  ActivationProfile activation(const Value& v, const std::string& name) const {
    const std::string where = fmt::format("activation '{}'", name);
    Table f(v, where);
    ActivationProfile a;
    if (f.has("constant")) {
      f.only({"constant"});
      a.kind = ActivationProfile::Kind::constant;
      a.constant = f.number("constant");
      if (!(a.constant >= 0 && a.constant <= 1)) f.error("constant", "an activation level must be in [0, 1]");
    } else if (f.has("t")) {
      f.only({"t", "a"});
      a.kind = ActivationProfile::Kind::table;
      a.t = f.numbers("t");
      a.a = f.numbers("a");
      if (a.t.size() != a.a.size() || a.t.empty()) f.error("a", "t and a need the same number (> 0) of values");
      for (std::size_t i = 1; i < a.t.size(); ++i)
        if (!(a.t[i] > a.t[i - 1])) f.error("t", "times must increase");
      for (double x : a.a)
        if (!(x >= 0 && x <= 1)) f.error("a", "activation levels must be in [0, 1]");
    } else {
      f.only({"a0", "a1", "a2", "ts1", "tr1", "tp", "tr2"});
      a.kind = ActivationProfile::Kind::quintic;
      try {
        a.quintic = biomech::make_activation_yeadon_hiley2000(f.number("a0"), f.number("a1"), f.number("a2"),
                                                              f.number("ts1"), f.number("tr1"), f.number("tp"),
                                                              f.number("tr2"), where);
      } catch (const std::invalid_argument& e) {
        fail(v.at, e.what());
      }
    }
    return a;
  }

  void actuators(const Table& root) {
    ActuatorSpec& a = s_.actuators;
    if (root.has("actuators")) {
      const Table t = root.table("actuators");
      t.only({"enabled", "formulation", "bilateral_factor"});
      a.enabled = t.boolean_or("enabled", true);
      const std::string f = t.string_or("formulation", "direct");
      if (f != "direct" && f != "sec") t.error("formulation", "formulation must be \"direct\" or \"sec\"");
      a.sec = f == "sec";
      a.generators.bilateral_factor = t.number_or("bilateral_factor", 1.0);
      if (!(a.generators.bilateral_factor > 0)) t.error("bilateral_factor", "bilateral_factor must be > 0");
    }
    const Value* list = root.get("actuator");
    if (!list) {
      if (root.has("activation")) fail(root.need("activation").at, "activations without [[actuator]]s");
      return;
    }
    const auto& es = entries(*list, "actuator");
    if (es.size() > biomech::kMaxGenerators)
      fail(list->at, fmt::format("at most {} actuators", biomech::kMaxGenerators));
    for (const Value& e : es) a.generators.generators.push_back(generator(e));
    const Table acts = root.table("activation");
    for (const auto& [k, v] : acts.value().fields) {
      bool known = false;
      for (const auto& g : a.generators.generators) known = known || g.name == k;
      if (!known) fail(v.at, fmt::format("activation '{}': no [[actuator]] of that name", k));
    }
    for (const auto& g : a.generators.generators) {
      const Value* v = acts.get(g.name.c_str());
      if (!v) fail(acts.value().at, fmt::format("no activation for actuator '{}'", g.name));
      a.activations.push_back(activation(*v, g.name));
    }
    for (const auto& g : a.generators.generators)
      for (const biomech::GeneratorAngle* ang : {&g.primary, &g.secondary})
        if ((ang == &g.primary || g.secondary_torque) && s_.joints[ang->joint].torque < 0)
          fail(list->at, fmt::format("actuator '{}': joint '{}' has no torque input", g.name,
                                     s_.joints[ang->joint].name));
  }

  // ---- passive ----
  void passive(const Value& v) {
    for (const Value& e : entries(v, "passive")) {
      Table t(e, fmt::format("passive '{}'", e.entry_name()));
      PassiveElement p;
      p.name = e.entry_name();
      const std::string law = t.string("law");
      if (law == "riener_edrich1999") {
        t.only({"name", "law", "enabled", "ankle", "knee", "hip", "bilateral_factor"});
        p.law = PassiveElement::Law::riener_edrich1999;
        const char* keys[3] = {"ankle", "knee", "hip"};
        for (int k = 0; k < 3; ++k) p.joints[k] = joint(t.string(keys[k]), t.need(keys[k]).at);
      } else if (law == "mtp_allen2010") {
        t.only({"name", "law", "enabled", "joint", "side", "bilateral_factor"});
        p.law = PassiveElement::Law::mtp_allen2010;
        p.joints[0] = joint(t.string("joint"), t.need("joint").at);
        const std::string side = t.string_or("side", "inferior");
        if (side == "inferior") p.side = biomech::MtpPassiveSide::inferior;
        else if (side == "superior") p.side = biomech::MtpPassiveSide::superior;
        else t.error("side", "side must be \"inferior\" or \"superior\"");
      } else {
        t.error("law", fmt::format("unknown passive law '{}' (riener_edrich1999, mtp_allen2010)", law));
      }
      p.bilateral_factor = t.number_or("bilateral_factor", 1.0);
      for (int j : p.joints)
        if (j >= 0 && s_.joints[j].torque < 0)
          fail(e.at, fmt::format("{}: joint '{}' has no torque input", t.where(), s_.joints[j].name));
      if (t.boolean_or("enabled", true)) s_.passive.push_back(p);
    }
  }

  // ---- integrator, events ----
  void integrator(const Table& t) {
    t.only({"rtol", "atol", "max_step_s", "max_steps", "max_restarts", "second_order_solver", "jacobian"});
    IntegratorSpec& i = s_.integrator;
    i.rtol = t.number_or("rtol", i.rtol);
    i.atol = t.number_or("atol", i.atol);
    i.max_step = t.number_or("max_step_s", i.max_step);
    const double steps = t.number_or("max_steps", static_cast<double>(i.max_steps));
    const double restarts = t.number_or("max_restarts", i.max_restarts);
    if (!(steps >= 1) || steps != std::floor(steps)) t.error("max_steps", "max_steps must be a whole number >= 1");
    if (!(restarts >= 0) || restarts != std::floor(restarts)) t.error("max_restarts", "max_restarts must be a whole number >= 0");
    i.max_steps = static_cast<long>(steps);
    i.max_restarts = static_cast<int>(restarts);
    i.second_order_solver = t.boolean_or("second_order_solver", i.second_order_solver);
    if (!(i.rtol > 0) || !(i.atol > 0)) t.error("rtol", "tolerances must be > 0");
    const std::string jac = t.string_or("jacobian", "automatic");
    if (jac == "analytic") i.jacobian = IntegratorSpec::Jacobian::analytic;
    else if (jac == "difference_quotient") i.jacobian = IntegratorSpec::Jacobian::difference_quotient;
    else if (jac != "automatic")
      t.error("jacobian", "jacobian: \"automatic\", \"analytic\" or \"difference_quotient\"");
    if (i.jacobian == IntegratorSpec::Jacobian::analytic) {
      const std::string missing = analytic_jacobian_missing(m_, s_);
      if (!missing.empty()) t.error("jacobian", fmt::format("jacobian = \"analytic\": {}", missing));
    }
  }

  void events(const Table& t) {
    t.only({"t_end_s", "takeoff_min_time_s", "stop_at_takeoff"});
    s_.events.t_end = t.number_or("t_end_s", s_.events.t_end);
    s_.events.takeoff_min_time = t.number_or("takeoff_min_time_s", s_.events.takeoff_min_time);
    s_.events.stop_at_takeoff = t.boolean_or("stop_at_takeoff", true);
    if (!(s_.events.t_end > 0)) t.error("t_end_s", "t_end_s must be > 0");
    if (!(s_.events.takeoff_min_time >= 0)) t.error("takeoff_min_time_s", "takeoff_min_time_s must be >= 0");
  }

  // ---- initial state ----
  void named_values(const Table& t, const char* key, bool speeds, std::vector<std::pair<int, double>>& out) const {
    if (!t.has(key)) return;
    for (const auto& [k, v] : t.table(key).value().fields)
      out.emplace_back(speeds ? speed(k, v.at) : coordinate(k, v.at), t.number_of(v, k.c_str()));
  }
  // joint name -> anatomical angle (deg in the file); angles outside a joint's range are refused
  void joint_values(const Table& t, const char* key, std::vector<std::pair<int, double>>& out, bool check_range) const {
    if (!t.has(key)) return;
    for (const auto& [k, v] : t.table(key).value().fields) {
      const int j = joint(k, v.at);
      const double x = t.number_of(v, k.c_str());
      const JointSpec& js = s_.joints[j];
      if (check_range && (x * kDeg < js.range_lo || x * kDeg > js.range_hi))
        fail(v.at, fmt::format("{}.{}.{} = {} deg is outside the range of motion of joint '{}', [{:g}, {:g}] deg", t.where(), key, k, x, k,
                               js.range_lo / kDeg, js.range_hi / kDeg));
      out.emplace_back(j, x * kDeg);
    }
  }

  void initial(const Table& t) {
    t.only({"coordinates", "speeds", "joint_angles_deg", "joint_rates_deg_s", "ground", "clearance", "com_velocity"});
    InitialSpec& in = s_.initial;
    in.at = t.value().at;
    named_values(t, "coordinates", false, in.q);
    named_values(t, "speeds", true, in.u);
    joint_values(t, "joint_angles_deg", in.joint_angle, true);
    joint_values(t, "joint_rates_deg_s", in.joint_rate, false);
    if (t.has("ground")) {
      const Table g = t.table("ground");
      g.only({"element", "height_m", "vertical_coordinate", "horizontal_element", "horizontal_coordinate",
              "horizontal_position_m"});
      for (const std::string& name : g.strings("element")) in.ground_elements.push_back(contact(name, g.need("element").at));
      if (in.ground_elements.empty()) g.error("element", "element must name at least one contact element");
      in.ground_element = in.ground_elements.front();
      in.ground_height = g.number_or("height_m", 0.0);
      if (!(in.ground_height >= 0)) g.error("height_m", "height_m must be >= 0");
      in.vertical_coordinate = coordinate(g.string("vertical_coordinate"), g.need("vertical_coordinate").at);
      if (g.has("horizontal_element")) {
        in.horizontal_element = contact(g.string("horizontal_element"), g.need("horizontal_element").at);
        in.horizontal_coordinate = coordinate(g.string("horizontal_coordinate"), g.need("horizontal_coordinate").at);
        in.horizontal_position = g.number_or("horizontal_position_m", 0.0);
      }
    }
    if (const Value* c = t.get("clearance")) {
      if (in.ground_element < 0) fail(c->at, "initial.clearance needs [initial.ground]");
      for (const Value& e : entries(*c, "initial.clearance")) {
        Table ct(e, fmt::format("initial.clearance '{}'", e.entry_name()));
        ct.only({"name", "height_m", "joint", "anterior", "max_abs_angle_deg"});
        InitialSpec::Clearance cl;
        cl.element = contact(e.entry_name(), ct.need("name").at);
        cl.height = ct.number("height_m");
        if (!(cl.height >= 0)) ct.error("height_m", "height_m must be >= 0");
        cl.joint = joint(ct.string("joint"), ct.need("joint").at);
        cl.anterior = ct.boolean_or("anterior", true);
        cl.max_abs_angle = ct.number_or("max_abs_angle_deg", 0.0) * kDeg;
        in.clearances.push_back(cl);
      }
    }
    if (t.has("com_velocity")) {
      const Table c = t.table("com_velocity");
      c.only({"x", "y", "outputs", "speeds"});
      in.com_velocity = true;
      in.com_target = {c.number("x"), c.number("y")};
      const auto outs = c.strings("outputs"), sp = c.strings("speeds");
      if (outs.size() != 2 || sp.size() != 2) c.error("outputs", "outputs and speeds: two names each (x, y)");
      for (int k = 0; k < 2; ++k) {
        in.com_outputs[k] = output(outs[k], c.need("outputs").at);
        in.com_speeds[k] = speed(sp[k], c.need("speeds").at);
      }
    }
  }

  void jump(const Table& t) {
    t.only({"com_height", "com_velocity", "gravity_parameter", "standing"});
    JumpSpec& j = s_.jump;
    j.enabled = true;
    j.com_height = output(t.string("com_height"), t.need("com_height").at);
    const auto v = t.strings("com_velocity");
    if (v.size() != 2) t.error("com_velocity", "com_velocity: two outputs (horizontal, vertical)");
    j.com_horizontal_velocity = output(v[0], t.need("com_velocity").at);
    j.com_vertical_velocity = output(v[1], t.need("com_velocity").at);
    j.gravity = model_index(m_, m_.parameter_names(), t.string("gravity_parameter"), "parameter",
                            t.need("gravity_parameter").at);
    const Table st = t.table("standing");
    st.only({"coordinates", "joint_angles_deg"});
    named_values(st, "coordinates", false, j.standing_q);
    joint_values(st, "joint_angles_deg", j.standing_joint_angle, false);
    if (s_.contacts.empty()) fail(t.value().at, "jump: the standing height needs contact elements");
  }

  // ---- outputs ----
  void output(const Table& t) {
    t.only({"dt_s", "columns", "actuator_columns", "impulse_columns"});
    s_.dt_out = t.number_or("dt_s", s_.dt_out);
    if (!(s_.dt_out > 0)) t.error("dt_s", "dt_s must be > 0");
    s_.actuator_columns = t.boolean_or("actuator_columns", false);
    s_.impulse_columns = t.boolean_or("impulse_columns", false);
    if (!t.has("columns")) return;
    const Value& cols = t.need("columns");
    if (!cols.is_array()) fail(cols.at, "output.columns must be a list of { name, output | input | contact }");
    for (const Value& c : cols.items) {
      Table ct(c, "output column");
      ct.only({"name", "output", "input", "contact", "quantity", "joint"});
      ColumnSpec col;
      col.name = ct.string("name");
      if (ct.has("output") + ct.has("input") + ct.has("contact") + ct.has("joint") != 1)
        fail(c.at, fmt::format("column '{}': give one of output, input, contact or joint", col.name));
      if (ct.has("quantity") && !ct.has("contact")) ct.error("quantity", "quantity goes with contact");
      if (ct.has("output")) {
        col.source = ColumnSpec::Source::output;
        col.index = output(ct.string("output"), ct.need("output").at);
      } else if (ct.has("input")) {
        col.source = ColumnSpec::Source::input;
        col.index = input(ct.string("input"), ct.need("input").at);
      } else if (ct.has("joint")) {
        col.source = ColumnSpec::Source::joint;
        col.index = joint(ct.string("joint"), ct.need("joint").at);
      } else if (ct.has("contact")) {
        col.index = contact(ct.string("contact"), ct.need("contact").at);
        const std::string q = ct.string("quantity");
        if (q == "compression") col.source = ColumnSpec::Source::compression;
        else if (q == "slip") col.source = ColumnSpec::Source::slip;
        else ct.error("quantity", "quantity must be \"compression\" or \"slip\"");
      } else {
        fail(c.at, fmt::format("column '{}': give output, input, contact or joint", col.name));
      }
      for (const ColumnSpec& o : s_.columns)
        if (o.name == col.name) fail(c.at, fmt::format("column '{}' appears twice", col.name));
      if (col.name == "time_s" || col.name.rfind("gen_", 0) == 0 || col.name.rfind("act_", 0) == 0 ||
          col.name.rfind("impulse_", 0) == 0)
        fail(c.at, fmt::format("column name '{}': time_s, gen_*, act_* and impulse_* are the generated columns'", col.name));
      s_.columns.push_back(col);
    }
  }

  // { key = "output" | ["output", ...] } -> keys and output lists
  void keyed_outputs(const Table& t, MetricSpec& m) const {
    for (const auto& [k, v] : t.table("of").value().fields) {
      std::vector<int> outs;
      if (v.kind == Value::Kind::string) outs.push_back(output(v.string, v.at));
      else if (v.is_array())
        for (const Value& e : v.items) {
          if (e.kind != Value::Kind::string) fail(e.at, "an output name must be a string");
          outs.push_back(output(e.string, e.at));
        }
      else fail(v.at, fmt::format("metric '{}': '{}' must name outputs", m.name, k));
      m.keys.push_back(k);
      m.of.push_back(outs);
    }
  }

  void metrics(const Value& v) {
    for (const Value& e : entries(v, "metric")) {
      Table t(e, fmt::format("metric '{}'", e.entry_name()));
      MetricSpec m;
      m.name = e.entry_name();
      const std::string kind = t.string("kind");
      if (kind == "peak") {
        t.only({"name", "kind", "output", "time_name"});
        m.kind = MetricSpec::Kind::peak;
        m.output = output(t.string("output"), t.need("output").at);
        m.time_name = t.string_or("time_name", "");
      } else if (kind == "compression" || kind == "slip") {
        t.only({"name", "kind"});
        m.kind = kind == "slip" ? MetricSpec::Kind::slip : MetricSpec::Kind::compression;
        for (const ContactElement& c : s_.contacts) m.keys.push_back(c.name);
      } else if (kind == "max") {
        t.only({"name", "kind", "of"});
        m.kind = MetricSpec::Kind::max;
        keyed_outputs(t, m);
      } else if (kind == "peak_ratio_pct") {
        t.only({"name", "kind", "of", "reference", "window_s"});
        m.kind = MetricSpec::Kind::peak_ratio_pct;
        m.output = output(t.string("reference"), t.need("reference").at);
        m.window = t.number("window_s");
        keyed_outputs(t, m);
        for (std::size_t k = 0; k < m.keys.size(); ++k)
          if (m.of[k].size() != 1) t.error("of", fmt::format("'{}': one output per key", m.keys[k]));
      } else {
        t.error("kind", fmt::format("unknown metric kind '{}' (peak, compression, slip, max, peak_ratio_pct)", kind));
      }
      for (const std::string& n : {m.name, m.time_name}) {
        if (n.empty()) continue;
        const char* fixed[] = {"contact_time_s", "jump_height_m", "taken_off", "takeoff_com_height_m",
                               "takeoff_com_velocity_m_s", "standing_com_height_m", "first_touchdown_s", "takeoff_s",
                               "flights_before_min", "flight_time_before_min_s", "t_final_s", "rhs_evaluations", "steps",
                               "events", "jacobians", "solver_restarts", "clamp_events_suspended", "wall_time_s"};
        if (std::find(std::begin(fixed), std::end(fixed), n) != std::end(fixed))
          fail(e.at, fmt::format("metric name '{}' is a key summary.json always has", n));
        for (const MetricSpec& o : s_.metrics)
          if (o.name == n || o.time_name == n) fail(e.at, fmt::format("metric name '{}' appears twice", n));
      }
      s_.metrics.push_back(m);
    }
  }

  const ScenarioFile& file_;
  const Model& m_;
  Simulation& s_;
  std::vector<std::pair<int, std::string>> driven_;
};

}  // namespace

std::string analytic_jacobian_missing(const Model& m, const Simulation& s) {
  if (!m.abi().forcing_jacobian || !m.abi().kinematics_jacobian)
    return fmt::format("model '{}' has no generated derivatives", m.name());
  if (s.contacts.empty()) return "";
  if (s.ground.output_group < 0) return "the contact elements' outputs are in no [[output_group]] of the model";
  if (!m.output_group(s.ground.output_group).jacobian)
    return fmt::format("output group '{}' reads u' or an input, so it has no derivatives",
                       m.output_group(s.ground.output_group).name);
  return "";
}

Simulation resolve_simulation(const ScenarioFile& file, const Model& model) {
  Simulation s;
  s.model = &model;
  s.name = file.path();
  Resolver(file, model, s).run();
  return s;
}

ScenarioModel scenario_model(const ScenarioFile& file) {
  const Value* m = file.root().get("model");
  if (!m || !m->is_table()) throw ScenarioError(fmt::format("{}:1:1: missing [model] with file = \"...\"", file.path()));
  const Table t(*m, "model");
  ScenarioModel out;
  out.file = t.string("file");
  return out;
}

double ActivationProfile::level(double time) const noexcept {
  switch (kind) {
    case Kind::quintic: return quintic.level(time);
    case Kind::constant: return constant;
    case Kind::table: {
      if (time <= t.front()) return a.front();
      if (time >= t.back()) return a.back();
      const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin());
      const double w = (time - t[i - 1]) / (t[i] - t[i - 1]);
      return a[i - 1] + w * (a[i] - a[i - 1]);
    }
  }
  return 0;
}

}  // namespace kanegen::simulate
