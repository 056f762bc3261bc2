// kanegen fit: where a matched simulation differs from its recording (docs/residuals.md). The
// residual (simulated - recorded) of each compared channel is split by phase (time windows) and by
// frequency band; each cell gets its share of the squared match score; each channel gets the
// statistics that point at a missing mechanism: bias, whiteness (autocorrelation) and the
// strongest cross-correlation with the simulation's state columns.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kanegen/fit/score.h"
#include "kanegen/signal/spectrum.h"

namespace kanegen::fit {

// a time window of the comparison, [from_s, to_s) in the simulation's time (s)
struct PhaseSpec {
  std::string name;
  double from_s = 0, to_s = 0;
};

struct ResidualOptions {
  std::vector<PhaseSpec> phases;          // need not cover the comparison; empty: one phase "all"
  std::vector<signal::Band> bands;        // empty: the thesis' 2-14 and 16-26 Hz
  double max_lag_s = 0.05;                // cross-correlation lags searched, both signs (s)
};

// one leaf of the score tree and its share of the squared match score: for S = sqrt(sum w_i c_i^2 /
// sum w_i) at every group, share(child) = share(group) w_i c_i^2 / sum_j w_j c_j^2 (the shares sum
// to 1 over the leaves)
struct LeafShare {
  std::string path;      // "score/grf/grf_vertical/grf_vertical_rms"
  std::string name, channel;
  Component::Kind kind = Component::Kind::rms;
  double value = 0;      // the leaf's score value
  double share = 0;      // of the squared match score
};
std::vector<LeafShare> leaf_shares(const ScoreDefinition& d, const ComponentValue& root);

// a channel's residual within one phase and band
struct ResidualCell {
  std::string channel, phase, band;
  double rms = 0;          // the channel's unit: sqrt(mean square over the phase x the band's power fraction)
  double channel_share = 0;  // of the channel's residual sum of squares over the whole comparison
  double score_share = 0;    // of the squared match score, through the channel's rms leaves
};

// what a channel's residual says as a whole
struct ChannelResidual {
  std::string channel;
  double rms = 0, bias = 0;        // the channel's unit
  double recorded_range = 0;       // max - min of the recorded channel
  double lag1_autocorrelation = 0; // of the uniformly resampled residual; ~0 white, ~1 systematic
  double decorrelation_s = 0;      // first lag where the autocorrelation falls below 1/e (s)
  double score_share = 0;          // of the squared match score, all its rms leaves
  struct Correlate {
    std::string column;
    double r = 0;                  // Pearson correlation of both detrended, at the best lag, in [-1, 1]
    double lag_s = 0;              // > 0: the residual follows the column
  };
  std::vector<Correlate> correlates;  // the state columns, by |r| decreasing
};

struct ResidualReport {
  std::vector<LeafShare> leaves;
  std::vector<ChannelResidual> channels;  // in the comparison's order
  std::vector<ResidualCell> cells;        // channel x phase x band, by score_share decreasing
};

// the analysis of one scored comparison. states: the simulation's columns to correlate with (e.g.
// joint angles and rates), on any time base (resampled to the residual's). Throws
// std::invalid_argument on a phase with to_s <= from_s or a channel with fewer than 8 samples.
ResidualReport analyse_residuals(const ScoreDefinition& d, const Breakdown& b, const Comparison& c,
                                 const std::map<std::string, Series>& states, const ResidualOptions& o);

// the residual on a uniform grid: step the median sample spacing, linear interpolation
Series uniform_residual(const Series& simulated, const Series& recorded);

// {"leaves": [...], "channels": [...], "cells": [...]} (docs/residuals.md); the `top` cells
// with the largest score shares only (0: all)
nlohmann::ordered_json to_json(const ResidualReport& r, std::size_t top = 0);

}  // namespace kanegen::fit
