#include "kanegen/data/processing.h"
#include "toml_fields.h"

namespace kanegen::data {

namespace {

namespace tf = toml_fields;

// a whole, non-negative number at t[key]
std::optional<std::size_t> count_of(const std::string& file, const toml::table& t, const std::string& key) {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  if (!n->is_integer() || n->as_integer()->get() < 0) tf::fail(file, n->source(), "'" + key + "' should be a whole number >= 0");
  return static_cast<std::size_t>(n->as_integer()->get());
}

std::string where_of(const std::string& file, const toml::source_region& s) {
  return file + ":" + std::to_string(s.begin.line) + ":" + std::to_string(s.begin.column);
}

void read_fill_gaps(const std::string& file, const toml::table& t, ProcessingStep& s) {
  tf::only_keys(file, t, {"op", "channels", "max_gap_samples", "method"});
  if (t.get("channels")) s.channels = tf::strings_of(file, t, "channels");
  s.max_gap_samples = count_of(file, t, "max_gap_samples").value_or(3);
  s.method = tf::string_of(file, t, "method", false).value_or("cubic");
  if (s.method != "cubic" && s.method != "linear") tf::fail(file, t.get("method")->source(), "method should be 'cubic' or 'linear'");
}

void read_grf_events(const std::string& file, const toml::table& t, ProcessingStep& s) {
  tf::only_keys(file, t, {"op", "force", "threshold_n", "min_contact_samples", "min_flight_samples"});
  s.force = tf::strings_of(file, t, "force");
  if (s.force.empty()) tf::fail(file, t.source(), "grf_events needs 'force', the vertical force channel(s) to sum");
  s.threshold_n = tf::number_of(file, t, "threshold_n", false).value_or(10.0);
  s.min_contact_samples = count_of(file, t, "min_contact_samples").value_or(1);
  if (s.min_contact_samples == 0) tf::fail(file, t.get("min_contact_samples")->source(), "min_contact_samples should be >= 1");
  s.min_flight_samples = count_of(file, t, "min_flight_samples").value_or(1);
  if (s.min_flight_samples == 0) tf::fail(file, t.get("min_flight_samples")->source(), "min_flight_samples should be >= 1");
}

void read_lowpass(const std::string& file, const toml::table& t, ProcessingStep& s) {
  tf::only_keys(file, t, {"op", "channels", "cutoff_hz", "method", "power_fraction", "split_at"});
  if (t.get("channels")) s.channels = tf::strings_of(file, t, "channels");
  const auto cutoff = tf::number_of(file, t, "cutoff_hz", false);
  s.method = tf::string_of(file, t, "method", false).value_or(cutoff ? "given" : "");
  if (s.method != "given" && s.method != "residual" && s.method != "cumulative_psd")
    tf::fail(file, t.source(), "lowpass needs cutoff_hz or method = 'residual' | 'cumulative_psd'");
  if (s.method == "given" && !(cutoff && *cutoff > 0)) tf::fail(file, t.source(), "lowpass with a given cut-off needs cutoff_hz > 0");
  s.cutoff_hz = cutoff.value_or(0);
  s.power_fraction = tf::number_of(file, t, "power_fraction", false).value_or(0.95);
  if (!(s.power_fraction > 0 && s.power_fraction <= 1)) tf::fail(file, t.source(), "power_fraction should be in (0, 1]");
  if (t.get("split_at")) s.split_at = tf::strings_of(file, t, "split_at");
}

void read_joint_centres(const std::string& file, const toml::table& t, ProcessingStep& s) {
  tf::only_keys(file, t, {"op", "marker_set", "leg_length_m", "leg_length_samples"});
  s.marker_set = tf::string_of(file, t, "marker_set", false).value_or("opencap");
  if (s.marker_set != "opencap") tf::fail(file, t.get("marker_set")->source(), "marker_set should be 'opencap' (the one set known)");
  s.leg_length_m = tf::number_of(file, t, "leg_length_m", false);
  if (const toml::node* n = t.get("leg_length_samples")) {
    const auto* a = n->as_array();
    if (!a || a->size() != 2 || !a->get(0)->is_integer() || !a->get(1)->is_integer() ||
        a->get(0)->as_integer()->get() < 0 || a->get(1)->as_integer()->get() <= a->get(0)->as_integer()->get())
      tf::fail(file, n->source(), "leg_length_samples should be [first, last) with 0 <= first < last");
    s.leg_length_first = static_cast<std::size_t>(a->get(0)->as_integer()->get());
    s.leg_length_last = static_cast<std::size_t>(a->get(1)->as_integer()->get());
  }
}

void read_sagittal_angles(const std::string& file, const toml::table& t, ProcessingStep& s) {
  tf::only_keys(file, t, {"op", "frame", "rear_foot_angle_rad"});
  s.frame = tf::string_of(file, t, "frame", false).value_or("opensim");
  if (s.frame != "opensim") tf::fail(file, t.get("frame")->source(), "frame should be 'opensim' (X anterior, Y up)");
  s.rear_foot_angle_rad = tf::number_of(file, t, "rear_foot_angle_rad", false).value_or(0.888189);
}

ProcessingStep read_step(const std::string& file, const toml::node& n) {
  if (!n.is_table()) tf::fail(file, n.source(), "each [[step]] should be a table");
  const auto& t = *n.as_table();
  ProcessingStep s;
  s.op = *tf::string_of(file, t, "op", true);
  s.where = where_of(file, t.source());
  if (s.op == "fill_gaps") read_fill_gaps(file, t, s);
  else if (s.op == "grf_events") read_grf_events(file, t, s);
  else if (s.op == "lowpass") read_lowpass(file, t, s);
  else if (s.op == "joint_centres") read_joint_centres(file, t, s);
  else if (s.op == "sagittal_angles") read_sagittal_angles(file, t, s);
  else tf::fail(file, t.get("op")->source(),
                "unknown op '" + s.op + "' (expected fill_gaps, grf_events, lowpass, joint_centres, sagittal_angles)");
  return s;
}

}  // namespace

ProcessingPlan read_processing_plan(const std::string& path) {
  const toml::table root = tf::load(path);
  tf::only_keys(path, root, {"step"});
  ProcessingPlan plan{path, {}};
  const toml::node* list = root.get("step");
  if (!list || !list->is_array_of_tables()) tf::fail(path, root.source(), "a processing plan needs [[step]] tables");
  for (const auto& n : *list->as_array()) plan.steps.push_back(read_step(path, n));
  return plan;
}

}  // namespace kanegen::data
