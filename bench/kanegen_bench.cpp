// kanegen benchmark: derive+emit time and right-hand-side time (M, F and the linear solve) for
// planar n-link chains and the 27-DOF floating compliant chain. Not a test: numbers only.
//   kanegen_bench [--json FILE] [--chains 3,5,10,...] [--no-floating]
// The SymPy baseline is added by bench/run, which runs bench/sympy_kane.py on the same chains.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "jit.h"
#include "kanegen/simulate/simulation.h"
#include "legacy_drop_jump.h"
#include "kanegen/dynamics.h"
#include "kanegen/gen/pipeline.h"
#include "reference/chain_models.h"
#include "reference/planar_chain.h"

namespace {

using clock_type = std::chrono::steady_clock;

struct Case {
  std::string name;
  int dof = 0;
  double sim_ms = -1;           // whole simulations (drop jump) only
  long sim_rhs_evaluations = 0, sim_steps = 0, sim_jacobians = 0, sim_newton = 0;
  long sim_peak_kib = -1, sim_batch2_peak_kib = -1;  // memory added at the peak: one run, two threads
  double derive_emit_s = 0, derive_s = 0, emit_s = 0, compile_s = 0;
  double rhs_ns = 0, mf_ns = 0, jacobian_ns = -1, differentiate_s = 0;  // jacobian_ns -1: no derivatives
  size_t operations = 0, intermediates = 0;
  double contact_time_s = 0, jump_height_m = 0;  // whole simulations
};

// best of `repeats` generations (the first one also warms GiNaC's caches); the model is the text
// `toml`, or the file `path` when toml is empty; with or without the first derivatives
Case measure(const std::string& name, const std::string& toml, int repeats, const std::string& path = "",
             bool derivatives = true) {
  using namespace kanegen;
  Case c;
  c.name = name;
  gen::ModelSpec spec = toml.empty() ? gen::load_model_spec(path) : gen::load_model_spec_from_string(toml, name + ".toml");
  gen::GeneratedModel g;
  double best = 1e300;
  for (int i = 0; i < repeats; ++i) {
    auto t0 = clock_type::now();
    g = gen::generate_model_from_spec(spec, name + ".toml", derivatives);
    double s = std::chrono::duration<double>(clock_type::now() - t0).count();
    if (s < best) {
      best = s;
      c.derive_s = g.derive_seconds;
      c.differentiate_s = g.differentiate_seconds;
      c.emit_s = g.emit_seconds;
    }
  }
  c.derive_emit_s = best;
  c.operations = g.code.operations;
  c.intermediates = g.equations.intermediates.size();
  auto t0 = clock_type::now();
  auto lib = cli::compile_and_load(g.code.source, g.system.name);
  c.compile_s = std::chrono::duration<double>(clock_type::now() - t0).count();
  Model m(lib->abi());
  Data d(m);
  c.dof = m.nu();

  // 64 random states, cycled, so that one state's branch history does not flatter the timing
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  const int ns = 64;
  std::vector<std::vector<double>> qs(ns, std::vector<double>(m.nq())), us(ns, std::vector<double>(m.nu()));
  for (int s = 0; s < ns; ++s) {
    for (auto& x : qs[s]) x = 0.5 * U(rng);
    for (auto& x : us[s]) x = U(rng);
  }
  std::vector<double> p = m.default_parameters(), r(m.nr(), 0.0);
  auto time_ns = [&](auto&& f) {
    std::vector<double> batches;
    long n = 1000;
    // calibrate to ~50 ms per batch
    for (;;) {
      auto a = clock_type::now();
      for (long i = 0; i < n; ++i) f(i % ns);
      double s = std::chrono::duration<double>(clock_type::now() - a).count();
      if (s > 0.05) break;
      n *= 2;
    }
    for (int b = 0; b < 7; ++b) {
      auto a = clock_type::now();
      for (long i = 0; i < n; ++i) f(i % ns);
      batches.push_back(std::chrono::duration<double, std::nano>(clock_type::now() - a).count() / n);
    }
    std::sort(batches.begin(), batches.end());
    return batches[batches.size() / 2];
  };
  volatile double sink = 0;
  c.rhs_ns = time_ns([&](int s) {
    forward_dynamics(m, d, 0, qs[s].data(), us[s].data(), r.data(), p.data());
    sink = sink + d.udot[0];
  });
  c.mf_ns = time_ns([&](int s) {
    m.abi().mass_matrix_forcing(0, qs[s].data(), us[s].data(), r.data(), p.data(), d.M.data(), d.F.data());
    sink = sink + d.F[0];
  });
  // the generated derivatives (forcing and kinematics) at u' = M^-1 F
  if (derivatives) c.jacobian_ns = time_ns([&](int s) {
    equation_derivatives(m, d, 0, qs[s].data(), us[s].data(), r.data(), p.data());
    sink = sink + d.dR_dq(0, 0);
  });
  return c;
}

// a line "Key:   N kB" of /proc/self/status, in KiB (-1 where unreadable)
long status_kib(const std::string& key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + ":", 0) == 0) return std::stol(line.substr(key.size() + 1));
  return -1;
}

// the resident memory `run` adds at its peak (KiB): the peak (VmHWM, reset to the current resident
// size through /proc/self/clear_refs) less the resident size before, the heap's free pages given
// back first; -1 where Linux does not tell
long peak_memory_added_kib(const std::function<void()>& run) {
  malloc_trim(0);  // free heap pages back to the system, so that the run's own show
  {
    std::ofstream reset("/proc/self/clear_refs");
    reset << "5";
    if (!reset) return -1;
  }
  const long before = status_kib("VmRSS");
  run();
  const long peak = status_kib("VmHWM");
  return before < 0 || peak < 0 ? -1 : peak - before;
}

// how a whole simulation is run: the scenario (its Newton matrices from the analytic Jacobian, or
// from difference quotients; with the analytic one and SUNDIALS' own unoptimised vector
// operations), or the reference driver of tests/reference on the same data
enum class Driver { analytic, difference_quotient, sundials_vector_ops, reference };

// one whole drop-jump simulation (touchdown to take-off) of a thesis scenario, best of `repeats`
Case measure_simulation(const std::string& name, const kanegen::Model& m, const std::string& scenario, Driver driver,
                        int repeats) {
  using namespace kanegen;
  const bool reference = driver == Driver::reference;
  const simulate::ScenarioFile file = simulate::ScenarioFile::load(std::string(KANEGEN_SOURCE_DIR) + "/examples/thesis/" + scenario);
  simulate::Simulation sim = simulate::resolve_simulation(file, m);
  if (driver == Driver::difference_quotient)
    sim.integrator.jacobian = simulate::IntegratorSpec::Jacobian::difference_quotient;
  const legacy::DropJumpSetup setup = legacy::setup_of(sim, true);
  if (driver == Driver::sundials_vector_ops) setenv("KANEGEN_SUNDIALS_VECTOR_OPS", "1", 1);
  Case c;
  c.name = name;
  c.dof = m.nu();
  c.sim_ms = 1e300;
  for (int i = 0; i < repeats; ++i) {
    auto t0 = clock_type::now();
    long rhs = 0, steps = 0, jac = 0, newton = 0;
    if (reference) {
      const auto r = legacy::simulate_drop_jump(m, setup, legacy::touchdown_state(m, setup.p, legacy::touchdown_of(file, sim, true)),
                                                legacy::options_of(sim));
      rhs = r.rhs_evaluations, steps = r.steps, jac = r.jacobians, newton = r.newton_iterations;
    } else {
      const auto r = simulate::simulate(sim, simulate::initial_state(sim));
      rhs = r.rhs_evaluations, steps = r.steps, jac = r.jacobians, newton = r.newton_iterations;
      c.contact_time_s = r.contact_time_s;
      c.jump_height_m = r.jump_height_m;
    }
    c.sim_ms = std::min(c.sim_ms, std::chrono::duration<double, std::milli>(clock_type::now() - t0).count());
    c.sim_rhs_evaluations = rhs;
    c.sim_steps = steps;
    c.sim_jacobians = jac;
    c.sim_newton = newton;
  }
  // memory: one run, and two at once on two threads
  auto one = [&] {
    if (reference)
      legacy::simulate_drop_jump(m, setup, legacy::touchdown_state(m, setup.p, legacy::touchdown_of(file, sim, true)),
                                 legacy::options_of(sim));
    else
      simulate::simulate(sim, simulate::initial_state(sim));
  };
  c.sim_peak_kib = peak_memory_added_kib(one);
  c.sim_batch2_peak_kib = peak_memory_added_kib([&] {
    std::thread a(one), b(one);
    a.join();
    b.join();
  });
  unsetenv("KANEGEN_SUNDIALS_VECTOR_OPS");
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  std::string json;
  std::vector<int> chains = {3, 5, 10, 15, 20, 25, 30};
  bool floating = true, derive = true;
  std::string only_simulation;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) {
      json = argv[++i];
    } else if (a == "--chains" && i + 1 < argc) {
      chains.clear();
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) chains.push_back(std::stoi(t));
    } else if (a == "--no-floating") {
      floating = false;
    } else if (a == "--simulations-only") {
      chains.clear();
      floating = derive = false;
    } else if (a == "--simulation" && i + 1 < argc) {
      only_simulation = argv[++i];
      chains.clear();
      floating = derive = false;
    } else {
      std::fprintf(stderr, "usage: kanegen_bench [--json FILE] [--chains 3,5,...] [--no-floating] [--simulations-only] "
                           "[--simulation NAME]\n");
      return 2;
    }
  }
  std::vector<Case> cases;
  for (int n : chains) {
    auto chain = kanegen::reference::default_planar_chain(n);
    // M and F only, as SymPy's KanesMethod derives them (a serial chain's derivatives grow as n^3)
    cases.push_back(measure(fmt::format("chain_{}", n), kanegen::reference::planar_chain_toml(chain, fmt::format("chain_{}", n)), 3,
                            "", false));
    std::fprintf(stderr, "  measured %s\n", cases.back().name.c_str());
  }
  if (floating) {
    cases.push_back(measure("floating_compliant_27", kanegen::reference::floating_compliant_chain_toml(13, 2, "floating_compliant_27"), 3));
  }
  // the thesis model (TD_v2) and its pin-joint twin
  const std::string models = std::string(KANEGEN_SOURCE_DIR) + "/models/drop_jump/";
  if (derive) {
    cases.push_back(measure("td_v2_compliant", "", 3, models + "compliant.toml"));
    cases.push_back(measure("td_v2_pin", "", 3, models + "pin.toml"));
  }
  // whole drop-jump simulations
  // the thesis models as kanegen run loads them: generated and compiled for this processor (JIT)
  auto load = [&](const std::string& file) {
    const kanegen::gen::GeneratedModel g = kanegen::gen::generate_model(models + file);
    return kanegen::cli::compile_and_load(g.code.source, g.system.name);
  };
  const auto compliant_lib = load("compliant.toml"), pin_lib = load("pin.toml");
  kanegen::Model compliant(compliant_lib->abi()), pin(pin_lib->abi());
  struct SimulationCase {
    const char* name;
    const kanegen::Model* model;
    const char* scenario;
    Driver driver;
  };
  const SimulationCase simulations[] = {
      {"drop_jump_compliant_sim", &compliant, "drop_jump.toml", Driver::analytic},
      {"drop_jump_compliant_dq", &compliant, "drop_jump.toml", Driver::difference_quotient},
      {"drop_jump_compliant_sundials_ops", &compliant, "drop_jump.toml", Driver::sundials_vector_ops},
      {"drop_jump_compliant_reference", &compliant, "drop_jump.toml", Driver::reference},
      {"drop_jump_pin_sim", &pin, "drop_jump_pin.toml", Driver::analytic},
      {"drop_jump_pin_dq", &pin, "drop_jump_pin.toml", Driver::difference_quotient},
      {"drop_jump_pin_sundials_ops", &pin, "drop_jump_pin.toml", Driver::sundials_vector_ops},
      {"drop_jump_pin_reference", &pin, "drop_jump_pin.toml", Driver::reference}};
  for (const SimulationCase& sc : simulations)
    if (only_simulation.empty() || only_simulation == sc.name)
      cases.push_back(measure_simulation(sc.name, *sc.model, sc.scenario, sc.driver, 5));
  fmt::print("{:<24} {:>4} {:>14} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9} {:>10} {:>10}\n", "case", "dof",
             "derive+emit s", "derive s", "diff s", "emit s", "compile s", "ops", "M,F ns", "rhs ns", "jac ns");
  for (const auto& c : cases) {
    if (c.sim_ms >= 0) {
      fmt::print("{:<24} {:>4}   simulation touchdown to take-off: {:.2f} ms, {} RHS evaluations, {} steps, {} "
                 "Jacobians, {} Newton iterations; memory added at the peak {} KiB, two threads at once {} KiB; "
                 "contact time {:.9f} s, jump height {:.9f} m\n",
                 c.name, c.dof, c.sim_ms, c.sim_rhs_evaluations, c.sim_steps, c.sim_jacobians, c.sim_newton,
                 c.sim_peak_kib, c.sim_batch2_peak_kib, c.contact_time_s, c.jump_height_m);
      continue;
    }
    fmt::print("{:<24} {:>4} {:>14.4f} {:>10.4f} {:>10.4f} {:>10.4f} {:>10.2f} {:>9} {:>9.0f} {:>10.0f} {:>10.0f}\n",
               c.name, c.dof, c.derive_emit_s, c.derive_s, c.differentiate_s, c.emit_s, c.compile_s, c.operations,
               c.mf_ns, c.rhs_ns, c.jacobian_ns);
  }
  if (!json.empty()) {
    std::string s = "{\"cases\": [";
    for (size_t i = 0; i < cases.size(); ++i) {
      const auto& c = cases[i];
      if (c.sim_ms >= 0) {
        s += fmt::format("{}\n  {{\"name\": \"{}\", \"dof\": {}, \"sim_ms\": {:.6g}, \"rhs_evaluations\": {}, "
                         "\"peak_kib\": {}, \"batch2_peak_kib\": {}, \"contact_time_s\": {:.17g}, "
                         "\"jump_height_m\": {:.17g}}}",
                         i ? "," : "", c.name, c.dof, c.sim_ms, c.sim_rhs_evaluations, c.sim_peak_kib,
                         c.sim_batch2_peak_kib, c.contact_time_s, c.jump_height_m);
        continue;
      }
      s += fmt::format("{}\n  {{\"name\": \"{}\", \"dof\": {}, \"derive_emit_s\": {:.6g}, \"rhs_ns\": {:.6g}, "
                       "\"mass_forcing_ns\": {:.6g}, \"jacobian_ns\": {:.6g}, \"differentiate_s\": {:.6g}, "
                       "\"compile_s\": {:.4g}, \"operations\": {}}}",
                       i ? "," : "", c.name, c.dof, c.derive_emit_s, c.rhs_ns, c.mf_ns, c.jacobian_ns, c.differentiate_s,
                       c.compile_s, c.operations);
    }
    s += "\n]}\n";
    FILE* f = std::fopen(json.c_str(), "w");
    if (!f) {
      std::fprintf(stderr, "%s: cannot write\n", json.c_str());
      return 1;
    }
    std::fputs(s.c_str(), f);
    std::fclose(f);
  }
  return 0;
}
