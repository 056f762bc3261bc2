// kanegen eval MODEL --state STATE.json: M, F, q', u' and outputs at one state, as JSON
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "jit.h"
#include "kanegen/dynamics.h"
#include "state.h"

namespace kanegen::cli {
namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  return fmt::format("{:.17g}", v);
}
std::string names(const std::vector<std::string>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + nlohmann::json(v[i]).dump();
  return s + "]";
}
std::string numbers(const double* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

}  // namespace

void add_eval_command(CLI::App& app) {
  struct Opts {
    std::string model, state;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("eval", "evaluate M, F, q', u' and the outputs of MODEL at a state (JSON on stdout)");
  cmd->add_option("MODEL", o->model, "model file (.toml)")->required();
  cmd->add_option("--state", o->state,
                  "JSON: {\"t\": 0, \"q\": {name: value}, \"u\": {...}, \"inputs\": {...}, \"parameters\": {...}}; "
                  "parameters not given take the model's defaults, q, u and inputs not given are 0")
      ->required();
  cmd->callback([o]() {
    std::ifstream f(o->state);
    if (!f) throw std::runtime_error(fmt::format("{}: cannot open the state file", o->state));
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(f);
    } catch (const nlohmann::json::parse_error& e) {
      // nlohmann's text is "[json.exception.parse_error.101] parse error at line L, column C: what"
      static const std::regex located(R"(^\[json\.exception\.[a-z_]+\.[0-9]+\] parse error at line ([0-9]+), column ([0-9]+): (.*)$)");
      std::cmatch m;
      if (std::regex_match(e.what(), m, located))
        throw std::runtime_error(fmt::format("{}:{}:{}: not valid JSON: {}", o->state, m[1].str(), m[2].str(), m[3].str()));
      throw std::runtime_error(fmt::format("{}: not valid JSON (byte {})", o->state, e.byte));
    }
    if (!j.is_object()) throw std::runtime_error(fmt::format("{}: the state must be a JSON object", o->state));
    static const std::set<std::string> keys = {"t", "q", "u", "inputs", "parameters"};
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!keys.count(it.key()))
        throw std::runtime_error(fmt::format("{}: unknown key \"{}\" (t, q, u, inputs, parameters)", o->state, it.key()));

    RunnableModel rm = load_runnable_model(o->model);
    const Model& m = *rm.model;
    State s(m);
    std::fill(s.q.begin(), s.q.end(), 0.0);
    std::fill(s.u.begin(), s.u.end(), 0.0);
    if (j.contains("t")) {
      if (!j["t"].is_number()) throw std::runtime_error(fmt::format("{}: \"t\" must be a number", o->state));
      s.t = j["t"].get<double>();
    }
    read_json_section(j, o->state, "q", m.q_names(), s.q, "coordinate");
    read_json_section(j, o->state, "u", m.u_names(), s.u, "speed");
    read_json_section(j, o->state, "inputs", m.input_names(), s.r, "input");
    read_json_section(j, o->state, "parameters", m.parameter_names(), s.p, "parameter");

    Data d(m);
    bool ok = forward_dynamics(m, d, s.t, s.q.data(), s.u.data(), s.r.data(), s.p.data());
    if (!ok) d.udot.setConstant(std::numeric_limits<double>::quiet_NaN());
    m.abi().outputs(s.t, s.q.data(), s.u.data(), d.udot.data(), s.r.data(), s.p.data(), d.y.data());
    const int nu = m.nu();
    std::string out = "{";
    out += "\"q_names\": " + names(m.q_names()) + ", \"u_names\": " + names(m.u_names()) + ",\n";
    out += "\"mass_matrix\": [";
    for (int r = 0; r < nu; ++r) out += std::string(r ? ",\n  " : "") + numbers(d.M.data() + r * nu, nu);
    out += "],\n\"forcing\": " + numbers(d.F.data(), nu) + ",\n";
    out += "\"qdot\": " + numbers(d.qdot.data(), m.nq()) + ",\n";
    out += "\"udot\": " + numbers(d.udot.data(), nu) + ",\n";
    out += "\"outputs\": {";
    for (int i = 0; i < m.ny(); ++i)
      out += std::string(i ? ", " : "") + nlohmann::json(m.output_names()[i]).dump() + ": " + num(d.y[i]);
    out += "}}\n";
    fmt::print("{}", out);
    if (!ok) throw std::runtime_error("the mass matrix is not positive definite at this state (udot is null)");
  });
}

}  // namespace kanegen::cli
