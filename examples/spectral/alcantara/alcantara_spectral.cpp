// Real-data example of the spectral toolkit: treadmill running, sacral
// accelerometer and belt-normal force at 500 Hz (Alcantara et al. 2022, PeerJ 10:e12752; files
// and units in shared/data/real/README.md, section C).
//
// For each of the 31 condition windows: stance onsets from the force (first sample above 10 N,
// contacts of at least 0.05 s), a 0.1 s window after each onset, mean and trend removed, padded
// to 0.5 s (df = 2 Hz), PSDs of the vertical, anterior-posterior and resultant acceleration and
// of the force in body weights (the whole-body centre-of-mass acceleration in g plus 1 g).
// PSDs are ensemble-averaged over the stances of each condition (speed, slope) and over all
// stances, and the 2-14 Hz (voluntary) and 16-26 Hz (impact) bands are summarised.
//
// usage: kanegen_alcantara_spectral DATA_DIR OUTDIR
//   DATA_DIR holds alcantara2022_{sacral_accel_running,normal_grf_running,conditions}.csv
//   writes OUTDIR/windows/window_NN.csv (time, vertical_g, ap_g, resultant_g, grf_bw, grf_n),
//   OUTDIR/ensemble_psd.csv, OUTDIR/band_summary.csv and OUTDIR/band_summary.txt
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kanegen/signal/events.h"
#include "kanegen/signal/spectrum.h"

namespace ks = kanegen::signal;

namespace {

const double standard_gravity = 9.80665;     // m/s^2
const double sampling_rate_hz = 500;          // README section C
const std::size_t window_samples = 2480;      // samples per condition window
const double trigger_threshold_n = 10;        // thesis §4.3.2
const double min_contact_s = 0.05;            // shorter runs above 10 N are noise in flight

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::stringstream in(line);
  while (std::getline(in, field, ',')) {
    if (!field.empty() && field.back() == '\r') field.pop_back();
    fields.push_back(field);
  }
  return fields;
}

double to_number(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw std::runtime_error(where + ": cannot read '" + text + "' as a number");
  return v;
}

// headerless numeric CSV, every row with `columns` values
std::vector<std::vector<double>> read_matrix(const std::string& path, std::size_t columns) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::vector<std::vector<double>> rows;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    const std::string where = path + ":" + std::to_string(number);
    if (fields.size() != columns)
      throw std::runtime_error(where + ": expected " + std::to_string(columns) + " values, found " +
                               std::to_string(fields.size()));
    std::vector<double> row(columns);
    for (std::size_t j = 0; j < columns; ++j) row[j] = to_number(fields[j], where);
    rows.push_back(std::move(row));
  }
  return rows;
}

struct Condition {
  double mass_kg, speed_mps, slope_deg;
};

std::vector<Condition> read_conditions(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  auto column = [&](const std::string& name) {
    for (std::size_t j = 0; j < header.size(); ++j)
      if (header[j] == name) return j;
    throw std::runtime_error(path + ":1: no column " + name);
  };
  const std::size_t mass = column("Mass"), speed = column("Speed"), slope = column("Slope");
  std::vector<Condition> conditions;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line);
    const std::string where = path + ":" + std::to_string(number);
    if (f.size() != header.size()) throw std::runtime_error(where + ": wrong number of fields");
    conditions.push_back({to_number(f[mass], where), to_number(f[speed], where), to_number(f[slope], where)});
  }
  return conditions;
}

// the signals analysed per stance
enum Signal { vertical, anterior_posterior, resultant_acc, force_bw, signal_count };
const char* const signal_names[signal_count] = {"vertical", "ap", "resultant", "grf"};

struct Group {
  std::string label;
  double speed_mps = 0, slope_deg = 0;
  std::size_t windows = 0;
  std::vector<ks::Spectrum> spectra[signal_count];
  std::vector<double> peak_resultant_g, peak_time_s;
};

std::string g(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

void write_window_csv(const std::string& path, const std::vector<double>& v, const std::vector<double>& ap,
                      const std::vector<double>& r, const std::vector<double>& f_bw, double body_weight_n) {
  std::ofstream out(path);
  out << "time,vertical_g,ap_g,resultant_g,grf_bw,grf_n\n";
  for (std::size_t i = 0; i < v.size(); ++i)
    out << g(double(i) / sampling_rate_hz) << ',' << g(v[i]) << ',' << g(ap[i]) << ',' << g(r[i]) << ','
        << g(f_bw[i]) << ',' << g(f_bw[i] * body_weight_n) << '\n';
  if (!out) throw std::runtime_error(path + ": write failed");
}

double mean(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return x.empty() ? NAN : s / double(x.size());
}

double standard_deviation(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return x.size() < 2 ? NAN : std::sqrt(s / double(x.size() - 1));
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DATA_DIR OUTDIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path data = argv[1], out = argv[2];
  std::filesystem::create_directories(out / "windows");

  // the three files: conditions, accelerations (vertical | AP, g), force (BW)
  const std::vector<Condition> conditions = read_conditions((data / "alcantara2022_conditions.csv").string());
  const auto accel = read_matrix((data / "alcantara2022_sacral_accel_running.csv").string(), 2 * window_samples);
  const auto force = read_matrix((data / "alcantara2022_normal_grf_running.csv").string(), window_samples);
  if (accel.size() != conditions.size() || force.size() != conditions.size())
    throw std::runtime_error("the data files disagree on the number of windows");

  // per condition (speed, slope) and over all windows
  std::map<std::pair<double, double>, Group> groups;
  Group all;
  all.label = "all";
  const ks::SpectralWindow window;  // 0.1 s, padded to 0.5 s, least-squares detrend
  const std::size_t n = ks::samples_in(window.window_s, sampling_rate_hz);
  std::size_t stances_total = 0;

  for (std::size_t w = 0; w < conditions.size(); ++w) {
    // signals of this window in g, force in BW and N
    const std::vector<double> v(accel[w].begin(), accel[w].begin() + window_samples);
    const std::vector<double> ap(accel[w].begin() + window_samples, accel[w].end());
    const std::vector<double> r = ks::resultant({v, ap});
    const std::vector<double>& f_bw = force[w];
    const double body_weight_n = conditions[w].mass_kg * standard_gravity;
    std::vector<double> f_n(f_bw);
    for (double& x : f_n) x *= body_weight_n;
    char name[32];
    std::snprintf(name, sizeof name, "window_%02zu.csv", w + 1);
    write_window_csv((out / "windows" / name).string(), v, ap, r, f_bw, body_weight_n);

    // stance onsets with a whole 0.1 s window after them
    const std::size_t min_contact = std::size_t(std::lround(min_contact_s * sampling_rate_hz));
    Group& group = groups[{conditions[w].speed_mps, conditions[w].slope_deg}];
    group.speed_mps = conditions[w].speed_mps;
    group.slope_deg = conditions[w].slope_deg;
    ++group.windows;
    ++all.windows;
    const std::vector<double>* signals[signal_count] = {&v, &ap, &r, &f_bw};
    for (std::size_t onset : ks::contact_onsets(f_n, trigger_threshold_n, min_contact)) {
      if (onset + n > window_samples) continue;
      for (int s = 0; s < signal_count; ++s) {
        const ks::Spectrum spectrum = ks::window_power_spectrum(*signals[s], sampling_rate_hz, onset, window);
        group.spectra[s].push_back(spectrum);
        all.spectra[s].push_back(spectrum);
      }
      const ks::Peak peak = ks::find_peak(ks::extract_window(r, onset, n), sampling_rate_hz);
      for (Group* target : {&group, &all}) {
        target->peak_resultant_g.push_back(peak.value);
        target->peak_time_s.push_back(peak.time_s);
      }
      ++stances_total;
    }
  }

  // ensemble PSDs over all stances, transfer functions relative to the force (in g)
  ks::Spectrum ensemble[signal_count];
  for (int s = 0; s < signal_count; ++s) ensemble[s] = ks::ensemble_average(all.spectra[s]);
  {
    std::ofstream csv(out / "ensemble_psd.csv");
    csv << "frequency_hz,vertical_psd,ap_psd,resultant_psd,grf_psd,vertical_tf_db,resultant_tf_db\n";
    const auto tf_vertical = ks::transfer_function_db(ensemble[vertical], ensemble[force_bw]);
    const auto tf_resultant = ks::transfer_function_db(ensemble[resultant_acc], ensemble[force_bw]);
    for (std::size_t k = 1; k < ensemble[vertical].frequency_hz.size(); ++k) {
      if (ensemble[vertical].frequency_hz[k] > 100) break;  // thesis §4.3.2: 2-100 Hz considered
      csv << g(ensemble[vertical].frequency_hz[k]);
      for (int s = 0; s < signal_count; ++s) csv << ',' << g(ensemble[s].psd[k]);
      csv << ',' << g(tf_vertical[k]) << ',' << g(tf_resultant[k]) << '\n';
    }
  }

  // band summary per condition and over all stances
  std::vector<Group*> rows;
  for (auto& [key, group] : groups) {
    char label[48];
    std::snprintf(label, sizeof label, "%.2f m/s %+g deg", group.speed_mps, group.slope_deg);
    group.label = label;
    rows.push_back(&group);
  }
  rows.push_back(&all);
  std::ofstream csv(out / "band_summary.csv");
  std::ofstream txt(out / "band_summary.txt");
  csv << "condition,speed_mps,slope_deg,windows,stances,peak_resultant_g_mean,peak_resultant_g_sd,"
         "peak_time_s_mean";
  const std::vector<ks::Band> bands = ks::thesis_bands();
  for (const ks::Band& b : bands) {
    const std::string band = g(b.low_hz) + "_" + g(b.high_hz) + "hz";
    for (int s = 0; s < signal_count; ++s) csv << ',' << signal_names[s] << "_power_" << band;
    csv << ",vertical_tf_db_" << band << ",resultant_tf_db_" << band;
  }
  csv << '\n';
  char line[512];
  std::snprintf(line, sizeof line, "%-18s %4s %6s %9s %8s | %-38s | %-38s\n", "condition", "win", "stance",
                "peak_g", "t_peak_s", "2-14 Hz: res g^2, vert g^2, TF vert/grf dB",
                "16-26 Hz: res g^2, vert g^2, TF vert/grf dB");
  txt << "Alcantara et al. 2022, sacral accelerometer, stance windows 0.1 s from force > 10 N,\n"
         "padded to 0.5 s, ensemble-averaged PSDs; band power = sum of P_k over the band;\n"
         "TF = 10 log10(band power of vertical acceleration / band power of force in BW)\n\n"
      << line;
  for (const Group* group : rows) {
    ks::Spectrum mean_spectrum[signal_count];
    for (int s = 0; s < signal_count; ++s) mean_spectrum[s] = ks::ensemble_average(group->spectra[s]);
    csv << '"' << group->label << "\"," << (group == &all ? "" : g(group->speed_mps)) << ','
        << (group == &all ? "" : g(group->slope_deg)) << ',' << group->windows << ','
        << group->peak_resultant_g.size() << ',' << g(mean(group->peak_resultant_g)) << ','
        << g(standard_deviation(group->peak_resultant_g)) << ',' << g(mean(group->peak_time_s));
    std::string text_bands;
    for (const ks::Band& b : bands) {
      for (int s = 0; s < signal_count; ++s) csv << ',' << g(ks::band_summary(mean_spectrum[s], b).power);
      const double tf_v = ks::band_transfer_db(mean_spectrum[vertical], mean_spectrum[force_bw], b);
      const double tf_r = ks::band_transfer_db(mean_spectrum[resultant_acc], mean_spectrum[force_bw], b);
      csv << ',' << g(tf_v) << ',' << g(tf_r);
      char cell[64];
      std::snprintf(cell, sizeof cell, " | %12.5f %12.5f %12.2f", ks::band_summary(mean_spectrum[resultant_acc], b).power,
                    ks::band_summary(mean_spectrum[vertical], b).power, tf_v);
      text_bands += cell;
    }
    csv << '\n';
    std::snprintf(line, sizeof line, "%-18s %4zu %6zu %9.3f %8.4f%s\n", group->label.c_str(), group->windows,
                  group->peak_resultant_g.size(), mean(group->peak_resultant_g), mean(group->peak_time_s),
                  text_bands.c_str());
    txt << line;
  }
  std::printf("%zu windows, %zu stances; wrote %s\n", all.windows, stances_total, out.string().c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "kanegen_alcantara_spectral: %s\n", e.what());
  return 1;
}
