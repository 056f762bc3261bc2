// kanegen compare A B: the same quantities of two models (model files or Autolev listings) at
// seeded random states. Coordinates, speeds, inputs and parameters are matched by name (case
// insensitive, as Autolev is); an input of one model that is an output (or variable) of the other
// gets that value; shared parameters take A's defaults in both.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "jit.h"
#include "kanegen/dynamics.h"
#include "kanegen/gen/pipeline.h"

namespace kanegen::cli {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
// index of a name, case insensitive, or -1
int find(const std::vector<std::string>& v, const std::string& n) {
  std::string k = lower(n);
  for (size_t i = 0; i < v.size(); ++i)
    if (lower(v[i]) == k) return static_cast<int>(i);
  return -1;
}
std::vector<std::string> only_in(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> out;
  for (const auto& x : a)
    if (find(b, x) < 0) out.push_back(x);
  return out;
}

struct Side {
  std::string path;
  gen::ModelSpec spec;
  std::vector<std::string> warnings;
  RunnableModel rm;
  std::vector<std::string> points;  // compared points, this model's spelling
};

const char* kPrefix = "cmp_point_";

// the points (and bodies' mass centres) both models name, as position outputs
void add_point_outputs(Side& a, Side& b) {
  auto names = [](const gen::ModelSpec& s) {
    std::vector<std::string> v;
    for (const auto& p : s.points) v.push_back(p.name);
    for (const auto& b : s.bodies)
      if (b.mass_centre_point.empty()) v.push_back(b.name);
    return v;
  };
  std::vector<std::string> na = names(a.spec), nb = names(b.spec);
  for (const auto& n : na) {
    int j = find(nb, n);
    if (j < 0) continue;
    a.points.push_back(n);
    b.points.push_back(nb[j]);
  }
  for (Side* s : {&a, &b})
    for (const auto& p : s->points) {
      gen::OutputSpec o;
      o.name = kPrefix + p;
      o.quantity = "position";
      o.point = p;
      o.frame = s->spec.newtonian;
      o.components = {'x', 'y', 'z'};
      o.loc = gen::SourceLoc{s->spec.file, 1, 1};
      s->spec.outputs.push_back(o);
    }
}

struct Eval {
  std::vector<double> q, u, r, p, M, F, y;
};

double rel_diff(const std::vector<double>& x, const std::vector<double>& y) {
  double d = 0, s = 1e-300;
  for (size_t i = 0; i < x.size(); ++i) {
    d = std::max(d, std::abs(x[i] - y[i]));
    s = std::max({s, std::abs(x[i]), std::abs(y[i])});
  }
  return x.empty() ? 0 : d / s;
}

}  // namespace

void add_compare_command(CLI::App& app) {
  struct Opts {
    std::string a, b, json;
    int samples = 20;
    unsigned seed = 1;
    double tolerance = 1e-9;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("compare", "compare two models (model files or .al listings) at random states");
  cmd->add_option("A", o->a, "first model (.toml or .al)")->required();
  cmd->add_option("B", o->b, "second model (.toml or .al)")->required();
  cmd->add_option("-n,--samples", o->samples, "number of random states (default 20)");
  cmd->add_option("--seed", o->seed, "random seed (default 1)");
  cmd->add_option("--tolerance", o->tolerance, "relative difference reported as equal (default 1e-9)");
  cmd->add_option("--json", o->json, "also write the comparison as JSON to this file");
  cmd->callback([o]() {
    Side A, B;
    A.path = o->a;
    B.path = o->b;
    for (Side* s : {&A, &B}) s->spec = gen::load_any_model_spec(s->path, &s->warnings);
    add_point_outputs(A, B);
    for (Side* s : {&A, &B}) s->rm = make_runnable(gen::generate_model_from_spec(s->spec, s->path));
    const Model& ma = *A.rm.model;
    const Model& mb = *B.rm.model;
    nlohmann::json out;
    out["a"] = o->a;
    out["b"] = o->b;
    out["samples"] = o->samples;
    out["seed"] = o->seed;
    // ---- structure
    auto names_list = [](const std::vector<std::string>& v) { return nlohmann::json(v); };
    nlohmann::json st;
    st["coordinates_only_in_a"] = names_list(only_in(ma.q_names(), mb.q_names()));
    st["coordinates_only_in_b"] = names_list(only_in(mb.q_names(), ma.q_names()));
    st["speeds_only_in_a"] = names_list(only_in(ma.u_names(), mb.u_names()));
    st["speeds_only_in_b"] = names_list(only_in(mb.u_names(), ma.u_names()));
    st["parameters_only_in_a"] = names_list(only_in(ma.parameter_names(), mb.parameter_names()));
    st["parameters_only_in_b"] = names_list(only_in(mb.parameter_names(), ma.parameter_names()));
    auto user_outputs = [](const Model& m) {
      std::vector<std::string> v;
      for (const auto& n : m.output_names())
        if (n.rfind(kPrefix, 0) != 0) v.push_back(n);
      return v;
    };
    std::vector<std::string> ya = user_outputs(ma), yb = user_outputs(mb);
    // inputs of one that the other computes are fed, not different
    std::vector<std::string> ra_fed, rb_fed, ra_free, rb_free;
    for (const auto& n : ma.input_names()) (find(mb.output_names(), n) >= 0 ? ra_fed : ra_free).push_back(n);
    for (const auto& n : mb.input_names()) (find(ma.output_names(), n) >= 0 ? rb_fed : rb_free).push_back(n);
    st["inputs_of_a_computed_by_b"] = names_list(ra_fed);
    st["inputs_of_b_computed_by_a"] = names_list(rb_fed);
    st["inputs_only_in_a"] = names_list(only_in(ra_free, mb.input_names()));
    st["inputs_only_in_b"] = names_list(only_in(rb_free, ma.input_names()));
    st["outputs_only_in_a"] = names_list(only_in(ya, yb));
    st["outputs_only_in_b"] = names_list(only_in(yb, ya));
    auto spec_names = [](const gen::ModelSpec& s, int kind) {
      std::vector<std::string> v;
      if (kind == 0)
        for (const auto& b : s.bodies) v.push_back(b.name);
      if (kind == 1)
        for (const auto& p : s.points) v.push_back(p.name);
      return v;
    };
    st["bodies_only_in_a"] = names_list(only_in(spec_names(A.spec, 0), spec_names(B.spec, 0)));
    st["bodies_only_in_b"] = names_list(only_in(spec_names(B.spec, 0), spec_names(A.spec, 0)));
    st["points_only_in_a"] = names_list(only_in(spec_names(A.spec, 1), spec_names(B.spec, 1)));
    st["points_only_in_b"] = names_list(only_in(spec_names(B.spec, 1), spec_names(A.spec, 1)));
    // parameter defaults that differ (the comparison uses A's)
    std::vector<double> pa = ma.default_parameters(), pb = mb.default_parameters();
    nlohmann::json pd = nlohmann::json::object();
    for (int i = 0; i < ma.np(); ++i) {
      int j = find(mb.parameter_names(), ma.parameter_names()[i]);
      if (j >= 0 && std::abs(pa[i] - pb[j]) > 1e-12 * (1 + std::abs(pa[i])))
        pd[ma.parameter_names()[i]] = {{"a", pa[i]}, {"b", pb[j]}};
    }
    st["parameter_defaults_differ"] = pd;
    out["structure"] = st;

    // ---- numbers at random states
    std::mt19937 rng(o->seed);
    std::uniform_real_distribution<double> uq(-0.5, 0.5), uu(-1.0, 1.0), ut(0.0, 0.3), ur(-100.0, 100.0);
    std::map<std::string, double> worst;      // block -> largest relative difference
    std::map<std::string, std::string> where;  // block -> sample and entry
    auto note = [&](const std::string& block, double d, const std::string& at) {
      if (!worst.count(block) || d > worst[block]) {
        worst[block] = d;
        where[block] = at;
      }
    };
    // matched speed indices
    std::vector<std::pair<int, int>> us;
    for (int i = 0; i < ma.nu(); ++i)
      if (int j = find(mb.u_names(), ma.u_names()[i]); j >= 0) us.push_back({i, j});
    int failed = 0;
    for (int s = 0; s < o->samples; ++s) {
      Eval ea, eb;
      double t = ut(rng);
      ea.q.resize(ma.nq());
      ea.u.resize(ma.nu());
      for (auto& x : ea.q) x = uq(rng);
      for (auto& x : ea.u) x = uu(rng);
      ea.r.resize(ma.nr());
      for (auto& x : ea.r) x = ur(rng);
      ea.p = pa;
      eb.q.resize(mb.nq());
      eb.u.resize(mb.nu());
      eb.r.resize(mb.nr());
      for (int j = 0; j < mb.nq(); ++j) {
        int i = find(ma.q_names(), mb.q_names()[j]);
        eb.q[j] = i >= 0 ? ea.q[i] : uq(rng);
      }
      for (int j = 0; j < mb.nu(); ++j) {
        int i = find(ma.u_names(), mb.u_names()[j]);
        eb.u[j] = i >= 0 ? ea.u[i] : uu(rng);
      }
      for (int j = 0; j < mb.nr(); ++j) {
        int i = find(ma.input_names(), mb.input_names()[j]);
        eb.r[j] = i >= 0 ? ea.r[i] : ur(rng);
      }
      eb.p = pb;
      for (int j = 0; j < mb.np(); ++j)
        if (int i = find(ma.parameter_names(), mb.parameter_names()[j]); i >= 0) eb.p[j] = pa[i];
      // evaluate both twice, feeding each one's inputs from the other's outputs
      Data da(ma), db(mb);
      auto run = [&](const Model& m, Data& d, Eval& e) {
        bool ok = forward_dynamics(m, d, t, e.q.data(), e.u.data(), e.r.data(), e.p.data());
        if (!ok) d.udot.setZero();
        m.abi().outputs(t, e.q.data(), e.u.data(), d.udot.data(), e.r.data(), e.p.data(), d.y.data());
        e.M.assign(d.M.data(), d.M.data() + m.nu() * m.nu());
        e.F.assign(d.F.data(), d.F.data() + m.nu());
        e.y.assign(d.y.data(), d.y.data() + m.ny());
        return ok;
      };
      auto feed = [&](const Model& to, Eval& e, const Model& from, const Eval& f) {
        for (int j = 0; j < to.nr(); ++j)
          if (int i = find(from.output_names(), to.input_names()[j]); i >= 0) e.r[j] = f.y[i];
      };
      run(ma, da, ea);
      feed(mb, eb, ma, ea);
      run(mb, db, eb);
      feed(ma, ea, mb, eb);
      run(ma, da, ea);
      feed(mb, eb, ma, ea);
      bool ok = run(mb, db, eb);
      if (!ok) ++failed;
      std::string at = fmt::format("sample {}", s);
      // M and F over the matched speeds, in A's order
      std::vector<double> Ma, Mb, Fa, Fb;
      double dmax = 0;
      std::string mw;
      for (auto [ia, ib] : us) {
        Fa.push_back(ea.F[ia]);
        Fb.push_back(eb.F[ib]);
        for (auto [ka, kb] : us) {
          Ma.push_back(ea.M[ia * ma.nu() + ka]);
          Mb.push_back(eb.M[ib * mb.nu() + kb]);
          double d = std::abs(Ma.back() - Mb.back());
          if (d > dmax) {
            dmax = d;
            mw = fmt::format("{}, M[{}][{}]", at, ma.u_names()[ia], ma.u_names()[ka]);
          }
        }
      }
      note("mass_matrix", rel_diff(Ma, Mb), mw.empty() ? at : mw);
      // forcing, and each row of it
      double fd = rel_diff(Fa, Fb);
      std::string fw = at;
      double fmax = 0;
      for (size_t k = 0; k < Fa.size(); ++k) {
        double d = std::abs(Fa[k] - Fb[k]);
        note("forcing:" + ma.u_names()[us[k].first], d / std::max({1e-300, std::abs(Fa[k]), std::abs(Fb[k])}), at);
        if (d > fmax) {
          fmax = d;
          fw = fmt::format("{}, F[{}]", at, ma.u_names()[us[k].first]);
        }
      }
      note("forcing", fd, fw);
      // points
      for (size_t k = 0; k < A.points.size(); ++k) {
        int ia = find(ma.output_names(), std::string(kPrefix) + A.points[k] + "_x");
        int ib = find(mb.output_names(), std::string(kPrefix) + B.points[k] + "_x");
        std::vector<double> xa(ea.y.begin() + ia, ea.y.begin() + ia + 3), xb(eb.y.begin() + ib, eb.y.begin() + ib + 3);
        note("point:" + A.points[k], rel_diff(xa, xb), at);
      }
      // outputs both have
      for (size_t i = 0; i < ya.size(); ++i) {
        int ja = find(ma.output_names(), ya[i]);
        int jb = find(mb.output_names(), ya[i]);
        if (jb < 0 || find(ma.input_names(), ya[i]) >= 0) continue;
        note("output:" + ya[i], rel_diff({ea.y[ja]}, {eb.y[jb]}), at);
      }
    }
    nlohmann::json res = nlohmann::json::object();
    for (auto& [k, v] : worst) res[k] = {{"max_rel_diff", v}, {"where", where[k]}};
    out["differences"] = res;
    out["states_where_b_mass_matrix_failed"] = failed;
    // ---- report
    fmt::print("compare {} (A) with {} (B): {} random states, seed {}\n", o->a, o->b, o->samples, o->seed);
    for (Side* s : {&A, &B})
      if (!s->warnings.empty()) fmt::print("  {} import: {} warnings (see kanegen import-autolev)\n", s->path, s->warnings.size());
    fmt::print("structure:\n");
    for (auto& [k, v] : st.items())
      if (!v.empty()) fmt::print("  {}: {}\n", k, v.dump());
    auto line = [&](const std::string& k) {
      double v = worst[k];
      fmt::print("  {:<28} {:10.3e}  {}{}\n", k, v, v <= o->tolerance ? "same" : "DIFFERENT", v <= o->tolerance ? "" : "  (" + where[k] + ")");
    };
    fmt::print("largest relative difference per block:\n");
    for (const char* k : {"mass_matrix", "forcing"}) line(k);
    fmt::print("forcing rows that differ:\n");
    for (auto& [k, v] : worst)
      if (k.rfind("forcing:", 0) == 0 && v > o->tolerance) line(k);
    fmt::print("points ({} in both):\n", A.points.size());
    for (auto& [k, v] : worst)
      if (k.rfind("point:", 0) == 0) line(k);
    int same_outputs = 0;
    for (auto& [k, v] : worst)
      if (k.rfind("output:", 0) == 0 && v <= o->tolerance) ++same_outputs;
    fmt::print("outputs in both: {} the same; different:\n", same_outputs);
    for (auto& [k, v] : worst)
      if (k.rfind("output:", 0) == 0 && v > o->tolerance) line(k);
    if (!o->json.empty()) {
      std::ofstream f(o->json);
      if (!f) throw std::runtime_error(fmt::format("{}: cannot write", o->json));
      f << out.dump(2) << "\n";
    }
  });
}

}  // namespace kanegen::cli
