// kanegen simulate MODEL --t-end T --out FILE.csv [--set name=value ...] [--input name=FILE.csv:column ...]
#include <chrono>
#include <filesystem>
#include <cstdlib>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "jit.h"
#include "kanegen/csv.h"
#include "kanegen/dynamics.h"
#include "kanegen/integrate.h"
#include "state.h"

namespace kanegen::cli {

namespace fs = std::filesystem;

void add_simulate_command(CLI::App& app) {
  struct Opts {
    std::string model, out;
    double t_end = 1, dt = 0.01, rtol = 1e-8, atol = 1e-10;
    std::string method = "bdf";
    std::vector<std::string> sets, inputs;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("simulate", "integrate MODEL with CVODE and write its state and outputs as CSV");
  cmd->add_option("MODEL", o->model, "model file (.toml)")->required();
  cmd->add_option("--t-end", o->t_end, "end time (s)")->required();
  cmd->add_option("--out", o->out, "CSV file: time, q..., u..., outputs...")->required();
  cmd->add_option("--dt", o->dt, "output interval (s), default 0.01");
  cmd->add_option("--rtol", o->rtol, "relative tolerance, default 1e-8");
  cmd->add_option("--atol", o->atol, "absolute tolerance, default 1e-10");
  cmd->add_option("--method", o->method, "bdf (stiff, default) or adams")->check(CLI::IsMember({"bdf", "adams"}));
  cmd->add_option("--set", o->sets, "name=value: a parameter, an initial q or u, or a constant input")->take_all();
  cmd->add_option("--input", o->inputs,
                  "name=FILE.csv[:column]: an input over time, linear between the file's rows (time in its first "
                  "column), its first and last values held outside them")->take_all();
  cmd->callback([o]() {
    RunnableModel rm = load_runnable_model(o->model, Equations::needed);  // its constraints solve the initial state
    const Model& m = *rm.model;
    State s(m);
    for (const auto& a : o->sets) set_by_name(m, s, a);
    solve_dependent_coordinates(*rm.generated, s);
    std::vector<std::pair<int, signal::LinearSeries>> series;
    for (const auto& a : o->inputs) {
      series.push_back(input_series(m, a));
      for (size_t k = 0; k + 1 < series.size(); ++k)
        if (series[k].first == series.back().first)
          throw std::runtime_error(fmt::format("--input '{}': input given twice", a));
    }
    auto inputs = [&s, &series](double t, const double*, const double*, double* out) {
      for (size_t i = 0; i < s.r.size(); ++i) out[i] = s.r[i];
      for (const auto& [i, f] : series) out[i] = f.at(t);
    };
    std::vector<std::string> cols = {"time"};
    for (const auto& n : m.q_names()) cols.push_back(n);
    for (const auto& n : m.u_names()) cols.push_back(n);
    for (const auto& n : m.output_names()) cols.push_back(n);
    CsvWriter csv(o->out, cols);
    Data data(m);
    std::vector<double> row(cols.size()), r_now(m.nr());
    long samples = 0;
    const auto t_start = std::chrono::steady_clock::now();
    double next_progress_s = 2;  // wall time of the next progress line
    auto sample = [&](double t, const double* q, const double* u) {
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      if (wall_s >= next_progress_s) {
        fmt::print(stderr, "simulate: t = {:.6g} of {} s ({:.0f} %), {:.0f} s\n", t, o->t_end, 100 * t / o->t_end, wall_s);
        next_progress_s = wall_s + 2;
      }
      row[0] = t;
      for (int i = 0; i < m.nq(); ++i) row[1 + i] = q[i];
      for (int i = 0; i < m.nu(); ++i) row[1 + m.nq() + i] = u[i];
      inputs(t, q, u, r_now.data());
      if (!compute_outputs(m, data, t, q, u, r_now.data(), s.p.data()))
        throw std::runtime_error(fmt::format("the mass matrix is singular at t = {}", t));
      for (int i = 0; i < m.ny(); ++i) row[1 + m.nq() + m.nu() + i] = data.y[i];
      csv.row(row);
      ++samples;
      return true;
    };
    IntegratorOptions io;
    io.rtol = o->rtol;
    io.atol = o->atol;
    io.method = o->method == "adams" ? IntegratorOptions::Method::adams : IntegratorOptions::Method::bdf;
    IntegrationStats st;
    try {
      st = integrate(m, s.q, s.u, s.p, 0.0, o->t_end, o->dt, io, sample, inputs);
    } catch (const std::exception& e) {
      // what was computed is kept, under a name that says it is incomplete
      if (samples == 0) throw;
      const fs::path out(o->out), kept = out.parent_path() / (out.stem().string() + ".incomplete" + out.extension().string());
      csv.close_as(kept.string());
      throw std::runtime_error(fmt::format("{}; kept {} sample{} (up to t = {}) in {}", e.what(), samples,
                                           samples == 1 ? "" : "s", row[0], kept.string()));
    }
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    csv.close();
    fmt::print("{}: simulated 0 to {} s ({} DOF): {} samples, {} steps, {} RHS evaluations, {:.3f} s; wrote {}\n",
               m.name(), st.t_final, m.nu(), samples, st.steps, st.rhs_evaluations + st.jacobian_rhs_evaluations, wall,
               o->out);
  });
}

}  // namespace kanegen::cli
