// Can the thesis model jump from the estimated touchdown state? The 105 activation parameters of the
// scenario (activation.<actuator>.a0, a1, a2, ts1, tr1, tp, tr2 for 15 actuators) are optimised for
// jump height with pagmo's CMA-ES, within the bounds of thesis §7.5.2 (a0 <= 0.5, ts1 >= -50 ms,
// ramps >= 70 ms, levels 0..1), starting from the scenario's (Appendix 5). Everything else is the
// scenario's. This separates "the model cannot jump" from "the Appendix 5 activations, fitted with
// the thesis' own touchdown state, do not transfer to the estimated one" (docs/simulation.md).
// The objective is the jump height (m) minus W per degree by which each joint leaves its range of
// motion (thesis Table 7.5, §7.5.4: the scenario's joint ranges, models/drop_jump/data/joints.toml),
// the largest excursion of each joint over the simulation summed over the joints; W is 0.1 m per
// degree unless --range-of-motion-penalty gives it (0: jump height alone, the body free to fold).
// --sigma: CMA-ES's initial step size (pagmo's sigma0; 0.1).
//   optimise_jump SCENARIO OUTDIR [--generations N] [--islands N] [--seed S] [--start ACTIVATIONS.toml]
//                 [--range-of-motion-penalty W] [--sigma S]
// SCENARIO: examples/thesis/drop_jump.toml (compliant) or drop_jump_pin.toml. Prints the best
// objective after every generation and rewrites OUTDIR/activations_optimised.toml (the checkpoint: the
// best activations so far, a scenario fragment) each time; at the end the best's jump height, take-off
// and each joint's range against Table 7.5, and OUTDIR/summary.json and OUTDIR/timeseries.csv of it.
// Stopped, it resumes from the checkpoint with --start (from its best point: CMA-ES's covariance is
// not saved).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/archipelago.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "drop_jump_compliant.h"
#include "drop_jump_pin.h"
#include "kanegen/simulate/simulation.h"

using namespace kanegen;
namespace fs = std::filesystem;

namespace {

std::string fmt_double(double v, const char* format = "%.17g") {
  char b[32];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

constexpr int kPer = 7;
const char* kKeys[kPer] = {"a0", "a1", "a2", "ts1", "tr1", "tp", "tr2"};

// the shared, read-only inputs of every fitness evaluation
struct Inputs {
  Model model;
  simulate::ScenarioFile file;
  std::vector<std::string> names;  // the varied numbers' dotted names (105)
  double rom_weight;               // m of jump height per degree outside the range of motion
};

constexpr double kRangeOfMotionWeight = 0.1;  // the default W (m per degree)

// the activations x (105) as a scenario fragment, written to a temporary file and renamed, so that
// an interrupted run leaves the previous checkpoint whole
void write_activations(const fs::path& path, const Inputs& in, const std::vector<double>& x, const std::string& header) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << header << "format = \"kanegen.scenario/1\"\n";
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::string& n = in.names[i];  // activation.<actuator>.<key>
      const std::size_t dot = n.rfind('.');
      if (i % kPer == 0) f << "\n[" << n.substr(0, dot) << "]\n";
      f << n.substr(dot + 1) << " = " << fmt_double(x[i]) << "\n";
    }
    f.close();
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

// the scenario with the activations x
simulate::ScenarioFile with(const Inputs& in, const std::vector<double>& x) {
  simulate::ScenarioFile f = in.file;
  for (std::size_t i = 0; i < x.size(); ++i) f.set_number(in.names[i], x[i]);
  return f;
}

// the time-series column of a joint's anatomical angle (rad)
std::string angle_column(const simulate::JointSpec& j) { return "range_of_motion." + j.name + "_rad"; }

// the scenario with the activations x, resolved, with a column of every joint's anatomical angle
simulate::Simulation resolve(const Inputs& in, const std::vector<double>& x) {
  simulate::Simulation sim = simulate::resolve_simulation(with(in, x), in.model);
  for (std::size_t j = 0; j < sim.joints.size(); ++j)
    sim.columns.push_back({simulate::ColumnSpec::Source::joint, angle_column(sim.joints[j]), static_cast<int>(j)});
  return sim;
}

simulate::SimulationResult run(const simulate::Simulation& sim) {
  return simulate::simulate(sim, simulate::initial_state(sim));
}

// a joint's smallest and largest anatomical angle (rad) over a simulation
struct AngleRange {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
};
AngleRange angle_range(const simulate::SimulationResult& r, const simulate::JointSpec& j) {
  const auto c = std::find(r.columns.begin(), r.columns.end(), angle_column(j)) - r.columns.begin();
  AngleRange a;
  for (const auto& row : r.rows) {
    a.lo = std::min(a.lo, row[c]);
    a.hi = std::max(a.hi, row[c]);
  }
  return a;
}

// the degrees by which a joint leaves its range of motion (0 inside it)
double excursion_deg(const AngleRange& a, const simulate::JointSpec& j) {
  return std::max({0.0, j.range_lo - a.lo, a.hi - j.range_hi}) * 180 / M_PI;
}

// §7.5.4's range-of-motion measure: every joint's largest excursion (deg), summed
double range_of_motion_excursion_deg(const simulate::Simulation& sim, const simulate::SimulationResult& r) {
  double sum = 0;
  for (const auto& j : sim.joints) sum += excursion_deg(angle_range(r, j), j);
  return sum;
}

// the jump height (m) of a simulation, continued below a jump so that every population has a
// direction (CMA-ES stops on a flat one): a take-off with the CoM falling scores its CoM height above
// standing less the drop its speed would add (vy |vy| / 2g: the score rises smoothly through vy = 0);
// a simulation still on the ground at t_end scores below every take-off, -2 m plus its CoM height at
// the end above standing
double jump_score(const simulate::Simulation& sim, const simulate::SimulationResult& r) {
  if (!r.taken_off) return -2.0 + r.jump_height_m;
  const double vy = r.takeoff_com_vy, g = std::abs(sim.p[sim.jump.gravity]);
  return r.jump_height_m - (vy < 0 ? vy * vy / (2 * g) : 0.0);
}

// the objective (m, maximised): the jump score less the range-of-motion penalty
double objective(const Inputs& in, const std::vector<double>& x) {
  const simulate::Simulation sim = resolve(in, x);
  const simulate::SimulationResult r = run(sim);
  return jump_score(sim, r) - in.rom_weight * range_of_motion_excursion_deg(sim, r);
}

// each joint's range over the simulation against its range of motion, one line per joint
void print_ranges(const simulate::Simulation& sim, const simulate::SimulationResult& r) {
  for (const auto& j : sim.joints) {
    const AngleRange a = angle_range(r, j);
    std::printf("  %-9s %7.1f .. %6.1f deg (range of motion %6.1f .. %6.1f): %.2f deg outside\n", j.name.c_str(),
                a.lo * 180 / M_PI, a.hi * 180 / M_PI, j.range_lo * 180 / M_PI, j.range_hi * 180 / M_PI,
                excursion_deg(a, j));
  }
}

struct MaxJumpHeight {
  std::shared_ptr<const Inputs> in;
  std::vector<double> fitness(const std::vector<double>& x) const {
    try {
      return {-objective(*in, x)};
    } catch (const std::exception&) {
      return {1e6};  // CVODE failure: worse than every simulation that runs, however far out of range
    }
  }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const {
    // §7.5.2: a0 <= 0.5, ts1 >= -0.05 s, ramp times >= 0.07 s, levels in [0, 1]; upper time bounds
    // span the contact (assumption: the thesis prints none)
    const std::vector<double> lo = {0, 0, 0, -0.05, 0.07, 0, 0.07}, hi = {0.5, 1, 1, 0.3, 0.4, 0.4, 0.4};
    std::vector<double> l, h;
    for (std::size_t g = 0; g < in->names.size() / kPer; ++g) {
      l.insert(l.end(), lo.begin(), lo.end());
      h.insert(h.end(), hi.begin(), hi.end());
    }
    return {l, h};
  }
  std::string get_name() const {
    return "kanegen drop jump: maximum jump height within the range of motion over the activations";
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s SCENARIO OUTDIR [--generations N] [--islands N] [--seed S] [--start FILE]"
                 " [--range-of-motion-penalty W] [--sigma S]\n",
                 argv[0]);
    return 2;
  }
  try {
    const fs::path out = argv[2];
    std::string start;
    unsigned generations = 40, islands = 2, seed = 1;
    double rom_weight = kRangeOfMotionWeight, sigma = 0.1;
    for (int i = 3; i + 1 < argc; i += 2) {
      const std::string a = argv[i], v = argv[i + 1];
      if (a == "--generations") generations = static_cast<unsigned>(std::stoul(v));
      else if (a == "--islands") islands = static_cast<unsigned>(std::stoul(v));
      else if (a == "--seed") seed = static_cast<unsigned>(std::stoul(v));
      else if (a == "--start") start = v;
      else if (a == "--range-of-motion-penalty") rom_weight = std::stod(v);
      else if (a == "--sigma") sigma = std::stod(v);
      else {
        std::fprintf(stderr, "optimise_jump: unknown option '%s'\n", a.c_str());
        return 2;
      }
    }
    simulate::ScenarioFile file = simulate::ScenarioFile::load(argv[1]);
    file.set("events.t_end_s=1.0");  // a simulation still on the ground at 1 s is scored by its CoM height
    // the model the scenario names, of the two built in
    const std::string model_file = simulate::scenario_model(file).file;
    const bool pin = fs::path(model_file).filename() == "pin.toml";
    const std::string which = pin ? "pin" : "compliant";
    if (!pin && fs::path(model_file).filename() != "compliant.toml")
      throw std::runtime_error("the scenario's model must be models/drop_jump/compliant.toml or pin.toml");
    auto in = std::make_shared<Inputs>(
        Inputs{Model(pin ? kanegen_model_drop_jump_pin() : kanegen_model_drop_jump_compliant()), file, {}, rom_weight});
    const simulate::Simulation sim0 = simulate::resolve_simulation(file, in->model);
    std::vector<double> x0;
    for (const auto& g : sim0.actuators.generators.generators)
      for (const char* k : kKeys) {
        in->names.push_back("activation." + g.name + "." + k);
        const simulate::Value* v = file.find(in->names.back());
        if (!v || !v->is_number()) throw std::runtime_error("the scenario has no " + in->names.back());
        x0.push_back(v->number);
      }
    if (!start.empty()) {
      const simulate::ScenarioFile from = simulate::ScenarioFile::load(start);
      // a start outside the bounds (e.g. a0 > 0.5) is clipped into them
      const auto [lo, hi] = MaxJumpHeight{in}.get_bounds();
      for (std::size_t i = 0; i < x0.size(); ++i) {
        const simulate::Value* v = from.find(in->names[i]);
        if (!v || !v->is_number()) throw std::runtime_error(start + ": no " + in->names[i]);
        x0[i] = std::clamp(v->number, lo[i], hi[i]);
      }
    }
    const double h0 = -MaxJumpHeight{in}.fitness(x0)[0];
    std::printf("%s model, %s activations: objective %.4f m (range-of-motion penalty %g m per degree)\n",
                which.c_str(), start.empty() ? "the scenario's" : start.c_str(), h0, rom_weight);
    fs::create_directories(out);
    const fs::path checkpoint = out / "activations_optimised.toml";
    auto header = [&](unsigned gen, double h) {
      return "# activations maximising jump height from the estimated touchdown state (examples/thesis/optimise_jump,\n# " +
             which + " model, generation " + std::to_string(gen) + " of " + std::to_string(generations) +
             ", CMA-ES x " + std::to_string(islands) + " islands, seed " + std::to_string(seed) + (start.empty() ? "" : ", start " + start) +
             ", range-of-motion penalty " + fmt_double(rom_weight, "%g") + " m per degree); objective " + fmt_double(h) + " m\n";
    };

    // islands of CMA-ES (one generation per evolve call, memory kept), each population seeded with
    // Appendix 5 so that the search starts from the thesis' matched activations
    const pagmo::problem prob{MaxJumpHeight{in}};
    const unsigned pop_size = 16;
    pagmo::archipelago archi;
    for (unsigned k = 0; k < islands; ++k) {
      pagmo::population pop(prob, pop_size - 1, seed + k);
      pop.push_back(x0);
      archi.push_back(pagmo::algorithm{pagmo::cmaes(1, -1, -1, -1, -1, sigma, 0.0, 0.0, true, true, seed + k)}, pop);
    }
    const auto t0 = std::chrono::steady_clock::now();
    double best = h0;
    std::vector<double> xbest = x0;
    for (unsigned g = 1; g <= generations; ++g) {
      archi.evolve(1);
      archi.wait_check();
      for (const auto& isl : archi) {
        const pagmo::population p = isl.get_population();
        if (-p.champion_f()[0] > best) {
          best = -p.champion_f()[0];
          xbest = p.champion_x();
        }
      }
      write_activations(checkpoint, *in, xbest, header(g, best));
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("generation %3u: best objective %.4f m (%.0f s, %u simulations; checkpoint %s)\n", g, best, s,
                  g * pop_size * islands, checkpoint.string().c_str());
      std::fflush(stdout);
    }

    // the best: its simulation
    const simulate::Simulation sim = resolve(*in, xbest);
    const auto r = run(sim);
    simulate::write_summary(r, (out / "summary.json").string());
    simulate::write_timeseries(r, (out / "timeseries.csv").string());
    std::printf("best: take-off %s at %.4f s, jump height %.4f m, take-off CoM vy %.3f m/s; %.2f deg outside the ranges"
                " of motion\n", r.taken_off ? "yes" : "NO", r.contact_time_s, r.jump_height_m, r.takeoff_com_vy,
                range_of_motion_excursion_deg(sim, r));
    print_ranges(sim, r);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "optimise_jump: %s\n", e.what());
    return 1;
  }
}
