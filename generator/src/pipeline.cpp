#include "kanegen/gen/pipeline.h"

#include "kanegen/atomic_file.h"

#include "kanegen/gen/autolev.h"
#include "kanegen/gen/constraints.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>


#include <fmt/format.h>

namespace kanegen::gen {

namespace fs = std::filesystem;

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

GeneratedModel generate_model_from_spec(const ModelSpec& spec, const std::string& source_label, bool derivatives) {
  GeneratedModel g;
  auto t0 = std::chrono::steady_clock::now();
  g.spec = spec;
  g.system = build_system(g.spec);
  g.equations = kanes_method(g.system);
  reduce_to_independent_speeds(g.system, g.equations);
  g.derive_seconds = seconds_since(t0);
  auto t1 = std::chrono::steady_clock::now();
  if (derivatives) g.derivatives = differentiate(g.system, g.equations);
  g.differentiate_seconds = seconds_since(t1);
  auto t2 = std::chrono::steady_clock::now();
  g.code = emit_cpp(g.system, g.equations, g.derivatives, EmitOptions{source_label, derivatives});
  g.emit_seconds = seconds_since(t2);
  return g;
}

ModelSpec load_any_model_spec(const std::string& model_path, std::vector<std::string>* warnings) {
  if (!is_autolev_file(model_path)) return load_model_spec(model_path);
  // an Autolev listing is imported in memory
  AutolevImport im = import_autolev(model_path);
  if (warnings) *warnings = im.warnings;
  return imported_model_spec(im);
}

GeneratedModel generate_model(const std::string& model_path, const std::string& source_root, const std::string& name,
                              bool derivatives) {
  auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> warnings;
  ModelSpec spec = load_any_model_spec(model_path, &warnings);
  if (!name.empty()) spec.name = name;
  double parse_s = seconds_since(t0);
  std::string label = model_path;
  if (!source_root.empty()) label = fs::relative(fs::absolute(model_path), fs::absolute(source_root)).generic_string();
  GeneratedModel g = generate_model_from_spec(spec, label, derivatives);
  g.derive_seconds += parse_s;
  g.warnings = warnings;
  return g;
}

void write_generated(const GeneratedModel& g, const std::string& dir, const std::string& depfile) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create directory ({})", dir, ec.message()));
  std::string base = (fs::path(dir) / g.system.name).string();
  write_file_atomically(base + ".h", g.code.header);
  write_file_atomically(base + ".cpp", g.code.source);
  if (!depfile.empty()) {
    // Makefile syntax: spaces in paths escaped
    auto escape = [](std::string p) {
      for (size_t i = 0; (i = p.find(' ', i)) != std::string::npos; i += 2) p.insert(i, "\\");
      return p;
    };
    std::string deps = escape(base + ".cpp") + ":";
    for (const auto& f : g.system.files) deps += " " + escape(fs::absolute(f).string());
    write_file_atomically(depfile, deps + "\n");
  }
}

}  // namespace kanegen::gen
