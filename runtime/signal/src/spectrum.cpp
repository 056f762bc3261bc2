#include "kanegen/signal/spectrum.h"

#include <kissfft.hh>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace kanegen::signal {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void require_same_grid(const Spectrum& a, const Spectrum& b, const char* who) {
  require(a.sampling_rate_hz == b.sampling_rate_hz && a.padded_samples == b.padded_samples &&
              a.psd.size() == b.psd.size() && !a.psd.empty(),
          std::string(who) + ": spectra are on different frequency grids (fs " +
              std::to_string(a.sampling_rate_hz) + " vs " + std::to_string(b.sampling_rate_hz) +
              " Hz, M " + std::to_string(a.padded_samples) + " vs " +
              std::to_string(b.padded_samples) + ")");
}

// bins k with low <= f_k <= high (a little slack for rounding of k df)
std::pair<std::size_t, std::size_t> band_bins(const Spectrum& s, const Band& band) {
  require(band.low_hz < band.high_hz, "band: low frequency must be below high frequency");
  const double slack = 1e-9 * s.frequency_step_hz;
  std::size_t first = s.frequency_hz.size(), last = 0;
  for (std::size_t k = 0; k < s.frequency_hz.size(); ++k) {
    if (s.frequency_hz[k] >= band.low_hz - slack && s.frequency_hz[k] <= band.high_hz + slack) {
      first = std::min(first, k);
      last = k;
    }
  }
  if (first > last) {
    std::ostringstream msg;
    msg << "band " << band.low_hz << "-" << band.high_hz << " Hz holds no frequency bin (step "
        << s.frequency_step_hz << " Hz, up to " << s.frequency_hz.back() << " Hz)";
    throw std::invalid_argument(msg.str());
  }
  return {first, last};
}

}  // namespace

std::vector<double> remove_mean_and_trend(const std::vector<double>& x, Detrend method) {
  require(x.size() >= 2, "remove_mean_and_trend: window needs at least 2 samples, has " +
                             std::to_string(x.size()));
  const std::size_t n = x.size();
  std::vector<double> y = x;
  if (method == Detrend::none) return y;

  // line through the end points: start and end become zero
  if (method == Detrend::end_points) {
    const double slope = (x[n - 1] - x[0]) / double(n - 1);
    for (std::size_t i = 0; i < n; ++i) y[i] -= x[0] + slope * double(i);
  }

  // least-squares line a + b (i - i_mean)
  if (method == Detrend::least_squares) {
    const double i_mean = 0.5 * double(n - 1);
    double sxx = 0, sxy = 0, mean = 0;
    for (std::size_t i = 0; i < n; ++i) mean += x[i];
    mean /= double(n);
    for (std::size_t i = 0; i < n; ++i) {
      sxx += (double(i) - i_mean) * (double(i) - i_mean);
      sxy += (double(i) - i_mean) * (x[i] - mean);
    }
    const double slope = sxy / sxx;
    for (std::size_t i = 0; i < n; ++i) y[i] -= slope * (double(i) - i_mean);
  }

  // mean removal (end-point detrending keeps start == end)
  double mean = 0;
  for (double v : y) mean += v;
  mean /= double(n);
  for (double& v : y) v -= mean;
  return y;
}

Spectrum power_spectrum(const std::vector<double>& window, double sampling_rate_hz,
                        std::size_t padded_samples) {
  const std::size_t n = window.size();
  require(n >= 2, "power_spectrum: window needs at least 2 samples, has " + std::to_string(n));
  require(std::isfinite(sampling_rate_hz) && sampling_rate_hz > 0,
          "power_spectrum: sampling rate must be positive");
  const std::size_t m = padded_samples == 0 ? n : padded_samples;
  require(m >= n, "power_spectrum: padded length " + std::to_string(m) +
                      " is shorter than the window (" + std::to_string(n) + " samples)");
  for (double v : window) require(std::isfinite(v), "power_spectrum: window holds a non-finite value");

  // zero-padded window through a complex FFT of length M (KissFFT)
  std::vector<std::complex<double>> in(m, 0.0), out(m);
  for (std::size_t i = 0; i < n; ++i) in[i] = window[i];
  kissfft<double> fft(m, false);
  fft.transform(in.data(), out.data());

  Spectrum s;
  s.sampling_rate_hz = sampling_rate_hz;
  s.signal_samples = n;
  s.padded_samples = m;
  s.frequency_step_hz = sampling_rate_hz / double(m);
  const std::size_t bins = m / 2 + 1;
  s.frequency_hz.resize(bins);
  s.amplitude.resize(bins);
  s.power.resize(bins);
  s.psd.resize(bins);

  // single-sided amplitude; power corrected for padding (eq 4.1); PSD (eq 4.2)
  const double padding_correction = double(m) / double(n);  // (N + L) / N
  for (std::size_t k = 0; k < bins; ++k) {
    const bool unpaired = k == 0 || (m % 2 == 0 && k == m / 2);
    s.frequency_hz[k] = double(k) * s.frequency_step_hz;
    s.amplitude[k] = (unpaired ? 1.0 : 2.0) * std::abs(out[k]) / double(m);
    s.power[k] = s.amplitude[k] * s.amplitude[k] * padding_correction;
    s.psd[k] = s.power[k] / s.frequency_step_hz;
  }
  return s;
}

std::size_t samples_in(double duration_s, double sampling_rate_hz) {
  require(std::isfinite(duration_s) && duration_s > 0 && std::isfinite(sampling_rate_hz) &&
              sampling_rate_hz > 0,
          "samples_in: duration and sampling rate must be positive");
  const double n = std::round(duration_s * sampling_rate_hz);
  require(n >= 2, "a duration of " + std::to_string(duration_s) + " s at " +
                      std::to_string(sampling_rate_hz) + " Hz holds fewer than 2 samples");
  return std::size_t(n);
}

Spectrum window_power_spectrum(const std::vector<double>& x, double sampling_rate_hz,
                               std::size_t start, const SpectralWindow& options) {
  const std::size_t n = samples_in(options.window_s, sampling_rate_hz);
  const std::size_t m = samples_in(options.padded_s, sampling_rate_hz);
  require(m >= n, "padded length " + std::to_string(options.padded_s) +
                      " s is shorter than the window " + std::to_string(options.window_s) + " s");
  require(start < x.size() && x.size() - start >= n,
          "window of " + std::to_string(n) + " samples from sample " + std::to_string(start) +
              " runs past the end of the signal (" + std::to_string(x.size()) + " samples)");
  const std::vector<double> window(x.begin() + std::ptrdiff_t(start),
                                   x.begin() + std::ptrdiff_t(start + n));
  return power_spectrum(remove_mean_and_trend(window, options.detrend), sampling_rate_hz, m);
}

Spectrum ensemble_average(const std::vector<Spectrum>& members) {
  require(!members.empty(), "ensemble_average: no spectra");
  Spectrum mean = members.front();
  std::fill(mean.amplitude.begin(), mean.amplitude.end(), 0.0);
  std::fill(mean.power.begin(), mean.power.end(), 0.0);
  std::fill(mean.psd.begin(), mean.psd.end(), 0.0);

  // sum per bin, then divide
  for (const Spectrum& s : members) {
    require_same_grid(mean, s, "ensemble_average");
    if (s.signal_samples != mean.signal_samples) mean.signal_samples = 0;
    for (std::size_t k = 0; k < mean.psd.size(); ++k) {
      mean.amplitude[k] += s.amplitude[k] * s.amplitude[k];
      mean.power[k] += s.power[k];
      mean.psd[k] += s.psd[k];
    }
  }
  const double count = double(members.size());
  for (std::size_t k = 0; k < mean.psd.size(); ++k) {
    mean.amplitude[k] = std::sqrt(mean.amplitude[k] / count);
    mean.power[k] /= count;
    mean.psd[k] /= count;
  }
  return mean;
}

std::vector<double> transfer_function_db(const Spectrum& site, const Spectrum& reference) {
  require_same_grid(site, reference, "transfer_function_db");
  std::vector<double> t(site.psd.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = 10.0 * std::log10(site.psd[k] / reference.psd[k]);
  return t;
}

std::vector<Band> parse_bands(const std::string& text) {
  std::vector<Band> bands;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    // "low-high" with numbers in Hz (the dash after the first character, so "-1-3" is read and
    // then refused for its negative low)
    const std::size_t begin = item.find_first_not_of(" \t");
    const std::size_t dash = begin == std::string::npos ? std::string::npos : item.find('-', begin + 1);
    Band b;
    bool ok = dash != std::string::npos;
    try {
      if (ok) {
        const std::string low = item.substr(0, dash), high = item.substr(dash + 1);
        std::size_t used_low = 0, used_high = 0;
        b.low_hz = std::stod(low, &used_low);
        b.high_hz = std::stod(high, &used_high);
        ok = low.find_first_not_of(" \t", used_low) == std::string::npos &&
             high.find_first_not_of(" \t", used_high) == std::string::npos;
      }
    } catch (const std::exception&) {
      ok = false;
    }
    require(ok, "bands: cannot read '" + item + "' as LOW-HIGH in Hz (e.g. 2-14,16-26)");
    require(std::isfinite(b.low_hz) && std::isfinite(b.high_hz) && b.low_hz >= 0 &&
                b.low_hz < b.high_hz,
            "bands: '" + item + "' needs 0 <= low < high");
    bands.push_back(b);
  }
  require(!bands.empty() && text.find_last_not_of(" \t") != std::string::npos &&
              text[text.find_last_not_of(" \t")] != ',',
          "bands: expected LOW-HIGH[,LOW-HIGH...] in Hz, got '" + text + "'");
  return bands;
}

BandSummary band_summary(const Spectrum& spectrum, const Band& band) {
  const auto [first, last] = band_bins(spectrum, band);
  BandSummary summary;
  summary.band = band;
  summary.bins = last - first + 1;
  summary.peak_psd = -1;
  double psd_sum = 0;
  for (std::size_t k = first; k <= last; ++k) {
    summary.power += spectrum.power[k];
    psd_sum += spectrum.psd[k];
    if (spectrum.psd[k] > summary.peak_psd) {
      summary.peak_psd = spectrum.psd[k];
      summary.peak_frequency_hz = spectrum.frequency_hz[k];
    }
  }
  summary.mean_psd = psd_sum / double(summary.bins);
  return summary;
}

double band_transfer_db(const Spectrum& site, const Spectrum& reference, const Band& band) {
  require_same_grid(site, reference, "band_transfer_db");
  const auto [first, last] = band_bins(site, band);
  double site_sum = 0, reference_sum = 0;
  for (std::size_t k = first; k <= last; ++k) {
    site_sum += site.psd[k];
    reference_sum += reference.psd[k];
  }
  return 10.0 * std::log10(site_sum / reference_sum);
}

double mean_band_transfer_db(const Spectrum& site, const Spectrum& reference, const Band& band) {
  const std::vector<double> t = transfer_function_db(site, reference);
  const auto [first, last] = band_bins(site, band);
  double sum = 0;
  for (std::size_t k = first; k <= last; ++k) sum += t[k];
  return sum / double(last - first + 1);
}

double cumulative_power_cutoff_hz(const Spectrum& spectrum, double fraction) {
  require(fraction > 0 && fraction <= 1,
          "cumulative_power_cutoff_hz: fraction must be in (0, 1], is " + std::to_string(fraction));
  double total = 0;
  for (double p : spectrum.power) total += p;
  require(total > 0, "cumulative_power_cutoff_hz: the spectrum holds no power");

  // first bin where the cumulative power reaches the fraction (relative slack for rounding)
  double cumulative = 0;
  for (std::size_t k = 0; k < spectrum.power.size(); ++k) {
    cumulative += spectrum.power[k];
    if (cumulative >= fraction * total * (1 - 1e-12)) return spectrum.frequency_hz[k];
  }
  return spectrum.frequency_hz.back();
}

}  // namespace kanegen::signal
