// Touchdown and take-off from the vertical ground reaction force, as thesis §7.3.1 defines them:
// touchdown is the first sample at which the force exceeds a threshold of 10 N, take-off the
// first later sample at which it has dropped below that threshold. Times are those samples'
// times (no interpolation between samples), so at 100 Hz each event is known to 0.01 s.
#ifndef KANEGEN_DATA_GRF_EVENTS_H
#define KANEGEN_DATA_GRF_EVENTS_H

#include <cstddef>
#include <optional>
#include <vector>

namespace kanegen::data {

// the thesis' threshold (§7.3.1, and 10 N in §4.3.2 too)
inline constexpr double kThesisGrfThresholdN = 10.0;

// one ground contact: samples [touchdown, takeoff) are above the threshold
struct Contact {
  std::size_t touchdown = 0;          // first sample above the threshold
  std::optional<std::size_t> takeoff; // first later sample below it; none if the record ends in contact
  double touchdown_s = 0;
  std::optional<double> takeoff_s;
};

// every contact in fz (n samples, N) at times t (n, s, increasing). A contact must stay above the
// threshold for at least min_contact_samples samples (1 = the thesis' rule; more skips noise
// spikes in flight). Contacts apart by fewer than min_flight_samples samples are one contact (1:
// every gap is a flight; more: a foot that bounces off the plate for a few samples after the
// impact stays in contact); the merged contact counts its whole length. A record that starts
// above the threshold has no touchdown at sample 0. Throws std::invalid_argument if t and fz
// differ in length or min_contact_samples or min_flight_samples is 0.
std::vector<Contact> find_contacts(const std::vector<double>& t, const std::vector<double>& fz,
                                   double threshold_n = kThesisGrfThresholdN,
                                   std::size_t min_contact_samples = 1, std::size_t min_flight_samples = 1);

// a drop jump's events: the first contact (landing from the box), its take-off and the next
// touchdown (landing from the jump)
struct DropJumpEvents {
  Contact contact;
  double contact_time_s = 0;             // takeoff_s - touchdown_s
  std::optional<double> landing_s;       // touchdown of the next contact
  std::optional<double> flight_time_s;   // landing_s - takeoff_s
};

// the drop-jump events of fz; throws std::invalid_argument when there is no complete contact
DropJumpEvents drop_jump_events(const std::vector<double>& t, const std::vector<double>& fz,
                                double threshold_n = kThesisGrfThresholdN,
                                std::size_t min_contact_samples = 1, std::size_t min_flight_samples = 1);

}  // namespace kanegen::data

#endif
