#include "model_record.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "kanegen/atomic_file.h"
#include "kanegen/gen/codegen.h"

namespace kanegen::cli {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr const char* kRecordFormat = "kanegen.model-record/1";

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

std::optional<std::string> file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  return gen::text_hash(ss.str());
}

std::string record_path(const std::string& dir, const std::string& model_path, const std::string& identity) {
  const std::string file = fs::absolute(model_path).lexically_normal().string();
  return (fs::path(dir) / fmt::format("record-{}.json", gen::text_hash(file + "\n" + identity))).string();
}

std::optional<ModelRecord> read_current_record(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const Json j = Json::parse(in);
    if (j.at("format") != kRecordFormat) return std::nullopt;
    ModelRecord r;
    for (const Json& f : j.at("files")) {
      r.files.emplace_back(f.at("path").get<std::string>(), f.at("hash").get<std::string>());
      if (file_hash(r.files.back().first) != r.files.back().second) return std::nullopt;
    }
    r.library = j.at("library").get<std::string>();
    r.name = j.at("name").get<std::string>();
    r.p_defaults = j.at("p").get<std::vector<double>>();
    r.q_initial = j.at("q").get<std::vector<double>>();
    r.u_initial = j.at("u").get<std::vector<double>>();
    r.warnings = j.at("warnings").get<std::vector<std::string>>();
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // not a record of this kanegen: derived again and rewritten
  }
}

void write_record(const std::string& path, const ModelRecord& r) {
  if (!all_finite(r.p_defaults) || !all_finite(r.q_initial) || !all_finite(r.u_initial)) return;
  Json files = Json::array();
  for (const auto& [file, hash] : r.files) files.push_back({{"path", file}, {"hash", hash}});
  const Json j = {{"format", kRecordFormat}, {"library", r.library}, {"name", r.name}, {"p", r.p_defaults},
                  {"q", r.q_initial}, {"u", r.u_initial}, {"warnings", r.warnings}, {"files", files}};
  write_file_atomically(path, j.dump(1) + "\n");
}

}  // namespace kanegen::cli
