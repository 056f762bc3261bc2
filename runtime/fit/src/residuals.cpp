// kanegen fit: where a matched simulation differs from its recording (residuals.h).
#include "kanegen/fit/residuals.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace kanegen::fit {
namespace {

// ---- the score tree's leaves and their shares -----------------------------------------------
void collect(const Component& k, const ComponentValue& v, const std::string& path, double share,
             std::vector<LeafShare>& out) {
  const std::string here = path.empty() ? k.name : path + "/" + k.name;
  if (k.kind != Component::Kind::rms_of) {
    out.push_back({here, k.name, k.channel, k.kind, v.value, share});
    return;
  }
  double sum = 0;
  for (std::size_t i = 0; i < v.of.size(); ++i) sum += (k.weights.empty() ? 1.0 : k.weights[i]) * v.of[i].value * v.of[i].value;
  for (std::size_t i = 0; i < v.of.size(); ++i) {
    const double w = k.weights.empty() ? 1.0 : k.weights[i];
    collect(k.of[i], v.of[i], here, sum > 0 ? share * w * v.of[i].value * v.of[i].value / sum : 0.0, out);
  }
}

// ---- signals on a uniform grid ----------------------------------------------------------------
double interpolate(const Series& s, double t) {
  if (t <= s.t.front()) return s.v.front();
  if (t >= s.t.back()) return s.v.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(s.t.begin(), s.t.end(), t) - s.t.begin());
  const double a = (t - s.t[hi - 1]) / (s.t[hi] - s.t[hi - 1]);
  return s.v[hi - 1] + a * (s.v[hi] - s.v[hi - 1]);
}

std::vector<double> on_grid(const Series& s, const Series& grid) {
  std::vector<double> out(grid.t.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = interpolate(s, grid.t[i]);
  return out;
}

double mean(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / x.size();
}

// x about its mean, and its sum of squares: what every lag of the autocorrelation divides by
struct Centred {
  std::vector<double> d;
  double ss = 0;
  explicit Centred(const std::vector<double>& x) : d(x) {
    const double m = mean(x);
    for (double& v : d) v -= m, ss += v * v;
  }
  // normalised autocorrelation at lag k
  double at(std::size_t k) const {
    double num = 0;
    for (std::size_t i = 0; i + k < d.size(); ++i) num += d[i] * d[i + k];
    return ss > 0 ? num / ss : 0.0;
  }
};

// Pearson correlation of a[i] and b[i - lag] over the overlap
double pearson(const std::vector<double>& a, const std::vector<double>& b, long lag) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  long n = 0;
  for (long i = std::max(0L, lag); i < static_cast<long>(a.size()) && i - lag < static_cast<long>(b.size()); ++i) {
    const double x = a[i], y = b[i - lag];
    sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
    ++n;
  }
  if (n < 3) return 0.0;
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  return va > 0 && vb > 0 ? (sab - sa * sb / n) / std::sqrt(va * vb) : 0.0;
}

// the fraction of x's sum of squares in each band and in the rest (last). x's mean (an offset over
// the phase) goes to the rest; what remains is split by its spectrum, zero-padded to at least
// 0.5 s (as the thesis' §4.3.2 spectra), with Parseval's weights of the single-sided spectrum (the
// DC and Nyquist bins once, the others twice). A window of T seconds resolves 1/T Hz: bands
// narrower than that share its power
std::vector<double> band_fractions(const std::vector<double>& x, double rate_hz, const std::vector<signal::Band>& bands) {
  std::vector<double> f(bands.size() + 1, 0.0);
  double ss = 0;
  for (double v : x) ss += v * v;
  if (x.size() < 4 || ss <= 0) {
    f.back() = ss > 0 ? 1.0 : 0.0;
    return f;
  }
  const std::vector<double> d = signal::remove_mean_and_trend(x, signal::Detrend::mean);
  double ss_d = 0;
  for (double v : d) ss_d += v * v;
  const signal::Spectrum s = signal::power_spectrum(d, rate_hz, std::max(d.size(), signal::samples_in(0.5, rate_hz)));
  const std::size_t M = s.padded_samples;
  std::vector<double> p(bands.size() + 1, 0.0);
  double total = 0;
  for (std::size_t k = 0; k < s.amplitude.size(); ++k) {
    const double w = (k == 0 || 2 * k == M) ? 1.0 : 0.5;
    const double pk = w * s.amplitude[k] * s.amplitude[k];
    total += pk;
    std::size_t b = 0;
    while (b < bands.size() && !(s.frequency_hz[k] >= bands[b].low_hz && s.frequency_hz[k] <= bands[b].high_hz)) ++b;
    p[b] += pk;
  }
  for (std::size_t b = 0; b < f.size(); ++b) f[b] = total > 0 ? (ss_d / ss) * p[b] / total : 0.0;
  f.back() += 1.0 - ss_d / ss;
  return f;
}

std::string band_name(const signal::Band& b) { return fmt::format("{:g}-{:g} Hz", b.low_hz, b.high_hz); }

ChannelResidual channel_statistics(const std::string& name, const Series& r, const Series& recorded,
                                   const std::map<std::string, Series>& states, double max_lag_s) {
  ChannelResidual c;
  c.channel = name;
  double ss = 0;
  for (double v : r.v) ss += v * v;
  c.rms = std::sqrt(ss / r.v.size());
  c.bias = mean(r.v);
  const auto [lo, hi] = std::minmax_element(recorded.v.begin(), recorded.v.end());
  c.recorded_range = *hi - *lo;
  const double dt = r.t[1] - r.t[0];
  const Centred centred(r.v);
  c.lag1_autocorrelation = centred.at(1);
  c.decorrelation_s = r.t.back() - r.t.front();
  for (std::size_t k = 1; k < r.v.size(); ++k)
    if (centred.at(k) < std::exp(-1.0)) {
      c.decorrelation_s = k * dt;
      break;
    }
  // both detrended (least squares) first: two signals that merely drift over the comparison would
  // otherwise correlate whatever they are
  const long lags = static_cast<long>(std::lround(max_lag_s / dt));
  const std::vector<double> rd = signal::remove_mean_and_trend(r.v, signal::Detrend::least_squares);
  for (const auto& [column, s] : states) {
    if (s.t.size() < 2) continue;
    const std::vector<double> x = signal::remove_mean_and_trend(on_grid(s, r), signal::Detrend::least_squares);
    ChannelResidual::Correlate best{column, 0.0, 0.0};
    for (long lag = -lags; lag <= lags; ++lag) {
      const double p = pearson(rd, x, lag);
      if (std::fabs(p) > std::fabs(best.r)) best = {column, p, lag * dt};
    }
    c.correlates.push_back(best);
  }
  std::stable_sort(c.correlates.begin(), c.correlates.end(),
                   [](const auto& a, const auto& b) { return std::fabs(a.r) > std::fabs(b.r); });
  return c;
}

// the phases as given, and the rest of the comparison as phase "other" when they leave samples out
std::vector<PhaseSpec> phases_over(const ResidualOptions& o, const Series& r) {
  std::vector<PhaseSpec> p = o.phases;
  for (const PhaseSpec& ph : p)
    if (!(ph.to_s > ph.from_s)) throw std::invalid_argument(fmt::format("phase '{}': to_s must be after from_s", ph.name));
  if (p.empty()) return {{"all", r.t.front(), r.t.back() + 1.0}};
  for (double t : r.t)
    if (std::none_of(p.begin(), p.end(), [t](const PhaseSpec& ph) { return t >= ph.from_s && t < ph.to_s; })) {
      p.push_back({"other", -1e300, 1e300});
      break;
    }
  return p;
}

}  // namespace

std::vector<LeafShare> leaf_shares(const ScoreDefinition& d, const ComponentValue& root) {
  std::vector<LeafShare> out;
  collect(d.root, root, "", 1.0, out);
  return out;
}

Series uniform_residual(const Series& simulated, const Series& recorded) {
  const std::size_t n = simulated.t.size();
  if (n < 8 || recorded.t.size() != n) throw std::invalid_argument("a residual needs >= 8 samples on one time base");
  std::vector<double> steps(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) steps[i] = simulated.t[i + 1] - simulated.t[i];
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double dt = steps[steps.size() / 2];
  if (!(dt > 0)) throw std::invalid_argument("a residual's time base must increase");
  Series diff{simulated.t, std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) diff.v[i] = simulated.v[i] - recorded.v[i];
  Series out;
  const auto m = static_cast<std::size_t>(std::floor((simulated.t.back() - simulated.t.front()) / dt + 1e-9)) + 1;
  for (std::size_t i = 0; i < m; ++i) out.t.push_back(simulated.t.front() + i * dt);
  out.v = on_grid(diff, out);
  return out;
}

ResidualReport analyse_residuals(const ScoreDefinition& d, const Breakdown& b, const Comparison& c,
                                 const std::map<std::string, Series>& states, const ResidualOptions& o) {
  ResidualReport rep;
  rep.leaves = leaf_shares(d, b.root);
  const std::vector<signal::Band> bands = o.bands.empty() ? signal::thesis_bands() : o.bands;
  for (const auto& [name, pair] : c.channels) {
    const Series r = uniform_residual(pair.first, pair.second);
    ChannelResidual ch = channel_statistics(name, r, pair.second, states, o.max_lag_s);
    for (const LeafShare& l : rep.leaves)
      if (l.kind == Component::Kind::rms && l.channel == name) ch.score_share += l.share;
    double total_ss = 0;
    for (double v : r.v) total_ss += v * v;
    const double rate = 1.0 / (r.t[1] - r.t[0]);
    for (const PhaseSpec& ph : phases_over(o, r)) {
      std::vector<double> x;
      for (std::size_t i = 0; i < r.t.size(); ++i)
        if (r.t[i] >= ph.from_s && r.t[i] < ph.to_s) x.push_back(r.v[i]);
      if (x.empty()) continue;
      double ss = 0;
      for (double v : x) ss += v * v;
      const std::vector<double> f = band_fractions(x, rate, bands);
      for (std::size_t k = 0; k < f.size(); ++k) {
        ResidualCell cell{name, ph.name, k < bands.size() ? band_name(bands[k]) : "rest", std::sqrt(ss * f[k] / x.size()),
                          total_ss > 0 ? ss * f[k] / total_ss : 0.0, 0.0};
        cell.score_share = ch.score_share * cell.channel_share;
        rep.cells.push_back(cell);
      }
    }
    rep.channels.push_back(std::move(ch));
  }
  std::stable_sort(rep.cells.begin(), rep.cells.end(),
                   [](const ResidualCell& a, const ResidualCell& b) { return a.score_share > b.score_share; });
  return rep;
}

nlohmann::ordered_json to_json(const ResidualReport& r, std::size_t top) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); };
  nlohmann::ordered_json j;
  j["leaves"] = nlohmann::ordered_json::array();
  for (const LeafShare& l : r.leaves)
    j["leaves"].push_back({{"path", l.path}, {"kind", kind_name(l.kind)}, {"channel", l.channel}, {"value", num(l.value)},
                           {"share", num(l.share)}});
  j["channels"] = nlohmann::ordered_json::array();
  for (const ChannelResidual& c : r.channels) {
    nlohmann::ordered_json cor = nlohmann::ordered_json::array();
    for (const auto& k : c.correlates) cor.push_back({{"column", k.column}, {"r", num(k.r)}, {"lag_s", num(k.lag_s)}});
    j["channels"].push_back({{"channel", c.channel}, {"rms", num(c.rms)}, {"bias", num(c.bias)},
                             {"recorded_range", num(c.recorded_range)}, {"lag1_autocorrelation", num(c.lag1_autocorrelation)},
                             {"decorrelation_s", num(c.decorrelation_s)}, {"score_share", num(c.score_share)},
                             {"correlates", cor}});
  }
  j["cells"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.cells.size() && (top == 0 || i < top); ++i) {
    const ResidualCell& c = r.cells[i];
    j["cells"].push_back({{"channel", c.channel}, {"phase", c.phase}, {"band", c.band}, {"rms", num(c.rms)},
                          {"channel_share", num(c.channel_share)}, {"score_share", num(c.score_share)}});
  }
  return j;
}

}  // namespace kanegen::fit
