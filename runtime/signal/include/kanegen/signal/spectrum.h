// Spectral analysis of impact accelerations after thesis §4.3.2 (eqs 4.1-4.3), following
// Shorten & Winslow (1992): window after contact, mean and trend removal, zero padding,
// single-sided amplitude spectrum, power corrected for the padding, power spectral density,
// ensemble averaging in the frequency domain, transfer functions in dB, band summaries.
//
// Conventions (docs/spectral.md):
//   x has N samples at fs (Hz) and is padded with L zeros to M = N + L; X_k = sum_n x_n e^{-2 pi i kn/M}
//   frequency_hz[k] = k fs / M,  k = 0 .. floor(M/2),  frequency step df = fs / M
//   amplitude A_k  = 2 |X_k| / M   (|X_k| / M at k = 0 and, for even M, at k = M/2): the amplitude
//                    of a sinusoid that lies on bin k (unpadded)
//   power     P_k  = A_k^2 (N + L) / N                                          (eq 4.1)
//   PSD       S_k  = P_k / df                                                    (eq 4.2)
//   transfer  T_k  = 10 log10(S_site,k / S_reference,k)   (dB)                   (eq 4.3)
// A signal in g gives A in g, P in g^2 and S in g^2/Hz.
#ifndef KANEGEN_SIGNAL_SPECTRUM_H
#define KANEGEN_SIGNAL_SPECTRUM_H

#include <cstddef>
#include <string>
#include <vector>

namespace kanegen::signal {

// how the mean and linear trend are removed from a window before the transform
enum class Detrend {
  none,           // leave the window as it is
  mean,           // subtract the mean only
  end_points,     // subtract the line through the first and last sample, then the mean: the
                  // window has mean zero and equal start and end values, as thesis §4.3.2
                  // words it; fragile on noisy data (two samples set the line)
  least_squares,  // subtract the least-squares line, which removes the mean too (MATLAB
                  // detrend, the thesis' tool; default, see docs/spectral.md)
};

// window x (N >= 2 samples, any unit) with its mean and linear trend removed as `method` says
std::vector<double> remove_mean_and_trend(const std::vector<double>& x,
                                          Detrend method = Detrend::least_squares);

// single-sided spectrum of one window, or the ensemble average of several
struct Spectrum {
  double sampling_rate_hz = 0;       // fs (Hz)
  std::size_t signal_samples = 0;    // N, samples of signal before padding (0 if an ensemble of
                                     // windows of different N)
  std::size_t padded_samples = 0;    // M = N + L, samples transformed
  double frequency_step_hz = 0;      // df = fs / M (Hz)
  std::vector<double> frequency_hz;  // (floor(M/2)+1) bin frequencies k df (Hz)
  std::vector<double> amplitude;     // (floor(M/2)+1) single-sided amplitude A_k (unit of x); for
                                     // an ensemble the root mean square of the members' A_k
  std::vector<double> power;         // (floor(M/2)+1) P_k = A_k^2 (N+L)/N, eq 4.1 (unit^2)
  std::vector<double> psd;           // (floor(M/2)+1) S_k = P_k / df, eq 4.2 (unit^2/Hz)
};

// spectrum of `window` (N >= 2 samples, used as given: no detrending) sampled at
// sampling_rate_hz (> 0), padded with zeros to padded_samples (>= N; 0 means no padding)
Spectrum power_spectrum(const std::vector<double>& window, double sampling_rate_hz,
                        std::size_t padded_samples = 0);

// the whole chain of thesis §4.3.2 for one signal
struct SpectralWindow {
  double window_s = 0.1;               // window length after the trigger (s)
  double padded_s = 0.5;               // total length after zero padding (s), >= window_s
  Detrend detrend = Detrend::least_squares;
};

// samples in a duration at fs: round(duration_s * fs); throws if below 2
std::size_t samples_in(double duration_s, double sampling_rate_hz);

// spectrum of x (samples at sampling_rate_hz) over the window starting at sample `start`:
// N = samples_in(window_s), detrended, padded to M = samples_in(padded_s)
Spectrum window_power_spectrum(const std::vector<double>& x, double sampling_rate_hz,
                               std::size_t start, const SpectralWindow& options = {});

// ensemble average in the frequency domain (thesis §4.3.2) of spectra on the same frequency grid
// (same fs and M): mean power and PSD per bin, amplitude as root mean square
Spectrum ensemble_average(const std::vector<Spectrum>& members);

// transfer function T_k = 10 log10(S_site,k / S_reference,k) (dB, eq 4.3), one value per bin;
// same grid required. 0/0 gives NaN, x/0 gives +inf, 0/x gives -inf (IEEE)
std::vector<double> transfer_function_db(const Spectrum& site, const Spectrum& reference);

// frequency band [low_hz, high_hz], bins with low_hz <= f_k <= high_hz
struct Band {
  double low_hz = 0;
  double high_hz = 0;
};

// the thesis' two components (§4.4.2): voluntary 2-14 Hz, impact shock 16-26 Hz
inline std::vector<Band> thesis_bands() { return {{2, 14}, {16, 26}}; }

// bands from text "2-14,16-26" (Hz); throws std::invalid_argument on bad text or low >= high
std::vector<Band> parse_bands(const std::string& text);

// what a band of one spectrum holds
struct BandSummary {
  Band band;
  std::size_t bins = 0;            // bins inside the band
  double power = 0;                // sum of P_k = sum of S_k df over the band (unit^2)
  double mean_psd = 0;             // mean of S_k over the band (unit^2/Hz)
  double peak_psd = 0;             // largest S_k in the band (unit^2/Hz)
  double peak_frequency_hz = 0;    // frequency of peak_psd (Hz)
};

// summary of `band` in `spectrum`; throws std::invalid_argument if no bin lies in the band
BandSummary band_summary(const Spectrum& spectrum, const Band& band);

// band transfer function 10 log10(sum S_site / sum S_reference) over the band's bins (dB):
// the ratio of band powers, insensitive to single bins near zero
double band_transfer_db(const Spectrum& site, const Spectrum& reference, const Band& band);

// arithmetic mean over the band's bins of the per-bin transfer function T_k (dB)
double mean_band_transfer_db(const Spectrum& site, const Spectrum& reference, const Band& band);

// lowest bin frequency (Hz) below or at which `fraction` (0 < fraction <= 1, e.g. 0.95 or 0.99)
// of the total power lies, from the cumulative sum of P_k (thesis §7.3.1, Antonsson & Mann 1985);
// throws std::invalid_argument if the spectrum holds no power
double cumulative_power_cutoff_hz(const Spectrum& spectrum, double fraction);

}  // namespace kanegen::signal

#endif
