#include "kanegen/data/grf_events.h"

#include <stdexcept>

namespace kanegen::data {

namespace {

// the runs above the threshold: [rise, first later sample below) with fz[rise-1] <= threshold
std::vector<std::pair<std::size_t, std::size_t>> runs_above(const std::vector<double>& fz, double threshold_n) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i = 1; i < fz.size(); ++i) {
    if (!(fz[i - 1] <= threshold_n && fz[i] > threshold_n)) continue;
    std::size_t j = i;
    while (j < fz.size() && !(fz[j] < threshold_n)) ++j;
    runs.emplace_back(i, j);
    i = j;
  }
  return runs;
}

}  // namespace

std::vector<Contact> find_contacts(const std::vector<double>& t, const std::vector<double>& fz, double threshold_n,
                                   std::size_t min_contact_samples, std::size_t min_flight_samples) {
  if (t.size() != fz.size()) throw std::invalid_argument("find_contacts: t and fz differ in length");
  if (min_contact_samples == 0) throw std::invalid_argument("find_contacts: min_contact_samples must be >= 1");
  if (min_flight_samples == 0) throw std::invalid_argument("find_contacts: min_flight_samples must be >= 1");
  std::vector<std::pair<std::size_t, std::size_t>> merged;
  for (const auto& run : runs_above(fz, threshold_n)) {
    if (!merged.empty() && run.first - merged.back().second < min_flight_samples) merged.back().second = run.second;
    else merged.push_back(run);
  }
  std::vector<Contact> out;
  for (const auto& [i, j] : merged) {
    if (j - i < min_contact_samples && j < fz.size()) continue;
    Contact c{i, std::nullopt, t[i], std::nullopt};
    if (j < fz.size()) c.takeoff = j, c.takeoff_s = t[j];
    out.push_back(c);
  }
  return out;
}

DropJumpEvents drop_jump_events(const std::vector<double>& t, const std::vector<double>& fz, double threshold_n,
                                std::size_t min_contact_samples, std::size_t min_flight_samples) {
  const auto contacts = find_contacts(t, fz, threshold_n, min_contact_samples, min_flight_samples);
  if (contacts.empty() || !contacts.front().takeoff)
    throw std::invalid_argument("drop_jump_events: the force has no complete contact (touchdown and take-off)");
  DropJumpEvents e;
  e.contact = contacts.front();
  e.contact_time_s = *e.contact.takeoff_s - e.contact.touchdown_s;
  if (contacts.size() > 1) {
    e.landing_s = contacts[1].touchdown_s;
    e.flight_time_s = *e.landing_s - *e.contact.takeoff_s;
  }
  return e;
}

}  // namespace kanegen::data
