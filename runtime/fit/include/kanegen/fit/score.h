// kanegen fit: the score of a match between a simulation and a recording (docs/score.md).
//
// A score definition is a tree of components and a list of penalties. Leaves compare one channel
// pair or one scalar pair; groups combine their children as an RMS; the tree's root is the match
// score, and every penalty is added to it to give the total. The thesis score (§7.5.3 eqs 7.1-7.5,
// §7.5.4 penalties) and its §7.7.1 variant are presets written in the same form (score_file.h).
#pragma once

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "kanegen/simulate/scenario_file.h"

namespace kanegen::fit {

// one sampled signal: t (n) s increasing, v (n) in the channel's unit
struct Series {
  std::vector<double> t, v;
};

// what one score evaluation compares: channels by the score's names, each simulated and recorded on
// the SAME time base (the caller resamples the recording at the simulation's samples over the phase
// it scores), and scalars (e.g. contact_time_s, jump_height_m, flight_time_before_min_s,
// max_horizontal_slip_m.toe)
struct Comparison {
  std::map<std::string, std::pair<Series, Series>> channels;  // name -> (simulated, recorded)
  std::map<std::string, double> simulated_scalars, recorded_scalars;
  std::map<std::string, Series> simulated_only;  // channels penalties read (deformations, joint angles)
};

// a component of the score tree
struct Component {
  enum class Kind {
    rms,         // RMS of (simulated - recorded) of `channel`, times the scale
    peak_value,  // |peak of simulated - peak of recorded| of `channel`, times the scale
    peak_time,   // |time of simulated peak - time of recorded peak| (s) of `channel`, times the scale
    scalar,      // |simulated - recorded| of the scalar `channel`, times the scale
    rms_of       // sqrt(sum w_i c_i^2 / sum w_i) of the children c_i (w_i = 1 unless given)
  };
  enum class Extreme { max, min };  // which peak peak_value / peak_time look at

  std::string name;
  Kind kind = Kind::rms;
  std::string channel;           // leaves: the channel (or, for scalar, the scalar) compared
  double scale = 1;              // leaves: score units per unit of the difference
  std::string scale_by_peak_of;  // rms, peak_value: also divide by max |recorded| of this channel
  Extreme extreme = Extreme::max;
  std::vector<Component> of;     // rms_of: the children (>= 1)
  std::vector<double> weights;   // rms_of: empty, or one weight (>= 0, not all 0) per child
  simulate::Location at;         // where it was defined
};

// a penalty added to the total. The measured quantity is m = scale * x + offset, x being the
// simulated scalar, or each sample of the simulated channel (from simulated_only, else the simulated
// half of channels).
struct Penalty {
  enum class Kind {
    over_limit,     // weight * max(0, max over samples of m - limit); `absolute`: |m| instead of m
    outside_range,  // weight * max(0, largest excursion of m below lo or above hi)
    per_unit        // weight * max(0, m) (a scalar only)
  };

  std::string name;
  Kind kind = Kind::over_limit;
  std::string scalar;   // exactly one of scalar and channel is set
  std::string channel;
  double scale = 1, offset = 0;
  bool absolute = false;
  double limit = 0;     // over_limit, in units of m
  double lo = 0, hi = 0;  // outside_range, in units of m (lo <= hi)
  double weight = 1;    // score per unit of m beyond the threshold
  simulate::Location at;
};

struct ScoreDefinition {
  Component root;                 // the match score
  std::vector<Penalty> penalties;  // added to it, in this order
  std::string preset;             // the preset it came from, or empty
};

// the evaluated tree, mirroring the definition's components
struct ComponentValue {
  std::string name;
  Component::Kind kind = Component::Kind::rms;
  double value = 0;
  std::vector<ComponentValue> of;  // rms_of: the children's values, in order
};

struct PenaltyValue {
  std::string name;
  Penalty::Kind kind = Penalty::Kind::over_limit;
  double measured = 0;  // the largest m (over_limit, per_unit) or largest excursion (outside_range)
  double value = 0;     // what it adds to the total (>= 0 for finite inputs)
  double limit = 0;     // over_limit: the penalty's limit (units of m)
  double lo = 0, hi = 0;  // outside_range: its range (units of m)
};

struct Breakdown {
  double total = 0;        // match + penalty
  double match = 0;        // the root component's value
  double penalty = 0;      // the sum of the penalties
  ComponentValue root;
  std::vector<PenaltyValue> penalties;  // in the definition's order
};

// the names a definition reads from a Comparison
struct Needs {
  std::set<std::string> channels;           // pairs (simulated, recorded)
  std::set<std::string> scalars;            // simulated and recorded
  std::set<std::string> simulated_scalars;  // penalties
  std::set<std::string> simulated_channels;  // penalties: simulated_only, or the simulated half of a pair
};
Needs needs(const ScoreDefinition& d);

// evaluate the definition on a comparison. Throws std::invalid_argument naming the component or
// penalty when something it reads is missing, a channel pair's time bases differ (sizes, or times by
// more than 1e-9 s), a series is empty, or a scale_by_peak_of channel's recorded peak is 0.
// Non-finite inputs give a non-finite total (the caller treats it as a failed simulation).
Breakdown evaluate(const ScoreDefinition& d, const Comparison& c);

// the match score as least squares (penalties not included): blocks of signed residuals whose
// squares sum to match^2, one block per leaf in the tree's order. An rms leaf gives one residual
// per sample, sqrt(W / n) x its scale x (simulated - recorded); a peak_value, peak_time or scalar
// leaf one, sqrt(W) x its scale x the signed difference. W is the leaf's share of the root, the
// product of w_i / sum w down the tree. Throws as evaluate does.
std::vector<std::vector<double>> least_squares_residuals(const ScoreDefinition& d, const Comparison& c);

// the kinds' names as written in score definitions ("rms", "rms_of", "over_limit", ...)
const char* kind_name(Component::Kind k);
const char* kind_name(Penalty::Kind k);

}  // namespace kanegen::fit
