#include <stdexcept>

#include <fmt/format.h>

#include "kanegen/data/gap_fill.h"
#include "kanegen/data/grf_events.h"
#include "kanegen/data/joint_angles.h"
#include "kanegen/data/joint_centres.h"
#include "kanegen/data/phase_filter.h"
#include "kanegen/data/processing.h"

namespace kanegen::data {

bool matches_pattern(const std::string& pattern, const std::string& name) {
  // iterative glob match with one backtrack point for the last '*'
  std::size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) ++p, ++n;
    else if (p < pattern.size() && pattern[p] == '*') star = p++, mark = n;
    else if (star != std::string::npos) p = star + 1, n = ++mark;
    else return false;
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

namespace {

std::vector<RecordingChannel*> selected(Recording& r, const std::vector<std::string>& patterns) {
  std::vector<RecordingChannel*> out;
  for (auto& c : r.channels)
    for (const auto& p : patterns)
      if (matches_pattern(p, c.name)) {
        out.push_back(&c);
        break;
      }
  return out;
}

// first sample of c at or after time_s (to a millionth of a sample interval)
std::size_t sample_at(const RecordingChannel& c, double time_s) {
  const double tol = c.rate_hz > 0 ? 1e-6 / c.rate_hz : 1e-12;
  std::size_t i = 0;
  while (i < c.t.size() && c.t[i] < time_s - tol) ++i;
  return i;
}

std::string fill_gaps_step(Recording& r, const ProcessingStep& s) {
  const auto method = gap_interpolation_from(s.method);
  std::size_t channels = 0, filled = 0;
  std::string long_gaps;
  for (auto* c : selected(r, s.channels)) {
    const auto gaps = fill_gaps(c->v, s.max_gap_samples, method);
    c->provenance.steps.push_back(describe_gaps(gaps, s.max_gap_samples, method));
    ++channels;
    for (const auto& g : gaps) {
      if (g.filled) ++filled;
      else long_gaps += fmt::format("{}{} ({} samples at {} s)", long_gaps.empty() ? "" : ", ", c->name, g.length, c->t[g.first]);
    }
  }
  return fmt::format("fill_gaps ({}, <= {} samples): {} channels, {} gaps filled; not filled: {}", s.method,
                     s.max_gap_samples, channels, filled, long_gaps.empty() ? "none" : long_gaps);
}

std::string grf_events_step(Recording& r, const ProcessingStep& s) {
  const RecordingChannel& first = r.channel(s.force.front());
  std::vector<double> sum(first.v.size(), 0.0);
  std::string names;
  for (const auto& name : s.force) {
    const auto& c = r.channel(name);
    if (c.t != first.t) throw DataError("force channel '" + name + "' is not on the grid of '" + first.name + "'");
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += c.v[i];
    names += (names.empty() ? "" : " + ") + name;
  }
  const auto e = drop_jump_events(first.t, sum, s.threshold_n, s.min_contact_samples, s.min_flight_samples);
  r.put(derived_channel(first, "grf_vertical", first.unit, sum, "sum of " + names));
  r.events["touchdown"] = e.contact.touchdown_s;
  r.events["takeoff"] = *e.contact.takeoff_s;
  if (e.landing_s) r.events["landing"] = *e.landing_s;
  return fmt::format("grf_events ({} > {} N): touchdown {} s, takeoff {} s, landing {}", names, s.threshold_n,
                     e.contact.touchdown_s, *e.contact.takeoff_s, e.landing_s ? fmt::format("{} s", *e.landing_s) : "none");
}

std::string lowpass_step(Recording& r, const ProcessingStep& s) {
  CutoffChoice choice;
  choice.method = cutoff_method_from(s.method);
  choice.cutoff_hz = s.cutoff_hz;
  choice.power_fraction = s.power_fraction;
  std::vector<std::string> split = s.split_at.value_or(std::vector<std::string>{});
  if (!s.split_at)
    for (const char* e : {"touchdown", "takeoff"})
      if (r.events.count(e)) split.push_back(e);
  const bool contact = r.events.count("touchdown") && r.events.count("takeoff");
  std::size_t n = 0;
  for (auto* c : selected(r, s.channels)) {
    if (!(c->rate_hz > 0)) throw DataError("channel '" + c->name + "' has no uniform rate to filter at");
    std::vector<std::size_t> cuts;
    for (const auto& e : split) cuts.push_back(sample_at(*c, r.event(e)));
    const std::size_t a = contact ? sample_at(*c, r.event("touchdown")) : 0, b = contact ? sample_at(*c, r.event("takeoff")) : c->v.size();
    const double fc = choose_cutoff(c->v, c->rate_hz, a, b, choice);
    c->v = lowpass_in_phases(c->v, c->rate_hz, fc, cuts);
    std::string phases;
    for (const auto& e : split) phases += fmt::format("{}{} ({} s)", phases.empty() ? "" : ", ", e, r.event(e));
    c->provenance.steps.push_back(fmt::format("low-pass: 4th-order zero-lag Butterworth at {:.3g} Hz ({}{}){}", fc, to_string(choice.method),
                                              choice.method == CutoffMethod::given ? "" : contact ? ", chosen over the contact" : ", chosen over the record",
                                              phases.empty() ? "" : "; phases filtered separately, split at " + phases));
    ++n;
  }
  return fmt::format("lowpass ({}): {} channels", s.method, n);
}

std::string joint_centres_step(Recording& r, const ProcessingStep& s) {
  OpenCapJointCentreOptions o;
  o.leg_length_m = s.leg_length_m ? *s.leg_length_m : leg_length_opencap(r, s.leg_length_first, s.leg_length_last);
  const auto added = opencap_joint_centres(r, o);
  return fmt::format("joint_centres (opencap, leg length {:.4f} m): {} tracks", o.leg_length_m, added.size());
}

std::string sagittal_angles_step(Recording& r, const ProcessingStep& s) {
  const auto added = add_sagittal_angles(r, opensim_sagittal_frame(), s.rear_foot_angle_rad);
  return fmt::format("sagittal_angles ({}): {} channels", s.frame, added.size());
}

std::string apply_step(Recording& r, const ProcessingStep& s) {
  if (s.op == "fill_gaps") return fill_gaps_step(r, s);
  if (s.op == "grf_events") return grf_events_step(r, s);
  if (s.op == "lowpass") return lowpass_step(r, s);
  if (s.op == "joint_centres") return joint_centres_step(r, s);
  if (s.op == "sagittal_angles") return sagittal_angles_step(r, s);
  throw DataError("unknown op '" + s.op + "'");
}

}  // namespace

std::vector<std::string> apply_processing(Recording& r, const ProcessingPlan& plan) {
  std::vector<std::string> log;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const auto& s = plan.steps[k];
    try {
      log.push_back(apply_step(r, s));
    } catch (const std::exception& e) {
      throw DataError(fmt::format("{}: step {} ({}): {}", s.where, k + 1, s.op, e.what()));
    }
  }
  return log;
}

}  // namespace kanegen::data
