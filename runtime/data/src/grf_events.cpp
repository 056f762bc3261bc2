#include "kanegen/data/grf_events.h"

#include <stdexcept>

namespace kanegen::data {

std::vector<Contact> find_contacts(const std::vector<double>& t, const std::vector<double>& fz, double threshold_n,
                                   std::size_t min_contact_samples) {
  if (t.size() != fz.size()) throw std::invalid_argument("find_contacts: t and fz differ in length");
  if (min_contact_samples == 0) throw std::invalid_argument("find_contacts: min_contact_samples must be >= 1");
  std::vector<Contact> out;
  // i runs over samples; a rise is fz[i-1] <= threshold < fz[i]
  for (std::size_t i = 1; i < fz.size(); ++i) {
    if (!(fz[i - 1] <= threshold_n && fz[i] > threshold_n)) continue;
    std::size_t j = i;
    while (j < fz.size() && !(fz[j] < threshold_n)) ++j;
    if (j - i < min_contact_samples && j < fz.size()) continue;
    Contact c{i, std::nullopt, t[i], std::nullopt};
    if (j < fz.size()) c.takeoff = j, c.takeoff_s = t[j];
    out.push_back(c);
    if (j == fz.size()) break;
    i = j;
  }
  return out;
}

DropJumpEvents drop_jump_events(const std::vector<double>& t, const std::vector<double>& fz, double threshold_n,
                                std::size_t min_contact_samples) {
  const auto contacts = find_contacts(t, fz, threshold_n, min_contact_samples);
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
