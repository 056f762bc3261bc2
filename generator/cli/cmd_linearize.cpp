// kanegen linearize MODEL --at STATE.json: A, B, M, C, K and the eigenvalues about an operating point
#include <chrono>
#include <fstream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "state.h"
#include "kanegen/atomic_file.h"
#include "kanegen/gen/constraints.h"
#include "kanegen/gen/linearize.h"
#include "kanegen/gen/pipeline.h"

namespace kanegen::cli {
namespace {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : "null"; }
std::string row(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}
std::string matrix(const gen::Matrix& m) {
  std::string s = "[";
  for (size_t i = 0; i < m.size(); ++i) s += (i ? ",\n    " : "") + row(m[i]);
  return s + "]";
}
std::string names(const std::vector<std::string>& v) { return nlohmann::json(v).dump(); }
std::string named(const std::vector<std::string>& n, const std::vector<double>& v) {
  std::string s = "{";
  for (size_t i = 0; i < n.size(); ++i) s += (i ? ", " : "") + nlohmann::json(n[i]).dump() + ": " + num(v[i]);
  return s + "}";
}

gen::OperatingPoint read_operating_point(const std::string& file, const gen::System& s) {
  std::ifstream f(file);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot open the operating point", file));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(fmt::format("{}: not valid JSON (byte {})", file, e.byte));
  }
  if (!j.is_object()) throw std::runtime_error(fmt::format("{}: the operating point must be a JSON object", file));
  static const std::set<std::string> keys = {"t", "q", "u", "inputs", "parameters"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!keys.count(it.key()))
      throw std::runtime_error(fmt::format("{}: unknown key \"{}\" (t, q, u, inputs, parameters)", file, it.key()));
  gen::OperatingPoint at;
  at.q.assign(s.q.size(), 0.0);
  at.u.assign(s.u.size(), 0.0);
  at.r.assign(s.r.size(), 0.0);
  at.p = s.p_defaults;
  if (j.contains("t")) {
    if (!j["t"].is_number()) throw std::runtime_error(fmt::format("{}: \"t\" must be a number", file));
    at.t = j["t"].get<double>();
  }
  read_json_section(j, file, "q", s.q_names, at.q, "coordinate", " (an independent one)");
  read_json_section(j, file, "u", s.u_names, at.u, "speed", " (an independent one)");
  read_json_section(j, file, "inputs", s.r_names, at.r, "input", " (an independent one)");
  read_json_section(j, file, "parameters", s.p_names, at.p, "parameter", " (an independent one)");
  return at;
}

std::string to_json(const gen::System& s, const gen::Linearization& l, double derive_seconds) {
  std::vector<std::string> state = l.q_names;
  state.insert(state.end(), l.u_names.begin(), l.u_names.end());
  std::string eig = "[";
  for (size_t i = 0; i < l.eigenvalues.size(); ++i)
    eig += fmt::format("{}[{}, {}]", i ? ", " : "", num(l.eigenvalues[i].real()), num(l.eigenvalues[i].imag()));
  eig += "]";
  std::string out = "{\n";
  out += "  \"state_names\": " + names(state) + ",\n";
  out += "  \"q_names\": " + names(l.q_names) + ", \"u_names\": " + names(l.u_names) + ", \"input_names\": " +
         names(l.r_names) + ",\n";
  out += "  \"operating_point\": {\"q\": " + named(s.q_names, l.q) + ",\n    \"u_dependent\": " +
         named(s.u_dependent_names, l.u_dependent) + ", \"udot\": " + row(l.udot) + "},\n";
  out += "  \"A\": " + matrix(l.A) + ",\n  \"B\": " + matrix(l.B) + ",\n";
  out += "  \"M\": " + matrix(l.M) + ",\n  \"C\": " + matrix(l.C) + ",\n  \"K\": " + matrix(l.K) + ",\n";
  out += "  \"H\": " + matrix(l.H) + ",\n  \"eigenvalues\": " + eig + ",\n";
  out += fmt::format("  \"seconds\": {{\"derive\": {}, \"linearize\": {}}}\n}}\n", num(derive_seconds), num(l.seconds));
  return out;
}

}  // namespace

void add_linearize_command(CLI::App& app) {
  struct Opts {
    std::string model, at, out;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("linearize", "linearise MODEL about an operating point: A, B, M, C, K and the "
                                                  "eigenvalues as JSON");
  cmd->add_option("MODEL", o->model, "model file (.toml) or Autolev listing (.al)")->required();
  cmd->add_option("--at", o->at,
                  "JSON: {\"t\": 0, \"q\": {name: value}, \"u\": {...}, \"inputs\": {...}, \"parameters\": {...}}; "
                  "independent speeds only; parameters not given take the model's defaults, the rest are 0")
      ->required();
  cmd->add_option("-o,--out", o->out, "write the JSON here (default: stdout)");
  cmd->callback([o]() {
    auto t0 = std::chrono::steady_clock::now();
    gen::ModelSpec spec = gen::load_any_model_spec(o->model);
    gen::System s = gen::build_system(spec);
    gen::Equations eq = gen::kanes_method(s);
    gen::reduce_to_independent_speeds(s, eq);
    double derive = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    gen::OperatingPoint at = read_operating_point(o->at, s);
    std::string json = to_json(s, gen::linearize(s, eq, at), derive);
    if (o->out.empty())
      fmt::print("{}", json);
    else
      write_file_atomically(o->out, json);
  });
}

}  // namespace kanegen::cli
