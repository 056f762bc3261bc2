// kanegen cache list | clean [--unused-days N] [--all]: the compiled models of the model cache
// and the records of the model files loaded (jit.h). A file's modification time is its last use:
// loading a model from the cache touches its library and its record.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "jit.h"

namespace kanegen::cli {

namespace {

namespace fs = std::filesystem;

struct Entry {
  fs::path path;
  std::uintmax_t bytes = 0;
  double idle_days = 0;  // since its last use
  enum class Kind { library, record, leftover } kind = Kind::leftover;  // leftover: of a failed or killed compile
};

std::vector<Entry> entries(const fs::path& dir) {
  std::vector<Entry> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  const auto now = fs::file_time_type::clock::now();
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    Entry x{e.path(), e.file_size(ec), 0, Entry::Kind::leftover};
    x.idle_days = std::chrono::duration<double>(now - e.last_write_time(ec)).count() / 86400.0;
    // "<name>-<16 hex digits>.so" is a library, "record-<16 hex digits>.json" a record;
    // "<name>-<hash>.<pid>.{cpp,so,log}" and a record's temporary are leftovers
    const std::string stem = e.path().stem().string();
    if (stem.find('.') == std::string::npos) {
      if (e.path().extension() == ".so") x.kind = Entry::Kind::library;
      if (e.path().extension() == ".json" && stem.rfind("record-", 0) == 0) x.kind = Entry::Kind::record;
    }
    out.push_back(x);
  }
  std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) { return a.path < b.path; });
  return out;
}

void list() {
  const fs::path dir = cache_dir();
  std::uintmax_t total = 0;
  std::size_t n = 0;
  for (const Entry& e : entries(dir)) {
    const char* what = e.kind == Entry::Kind::record ? "record of a model file, " : "";
    fmt::print("{:<60} {:>8.1f} kB  {}\n", e.path.filename().string(), e.bytes / 1024.0,
               e.kind == Entry::Kind::leftover ? std::string("left by an unfinished compile")
                                               : fmt::format("{}used {:.1f} days ago", what, e.idle_days));
    total += e.bytes;
    ++n;
  }
  fmt::print("{}: {} files, {:.1f} MB\n", dir.string(), n, total / 1048576.0);
}

void clean(double unused_days, bool all) {
  const fs::path dir = cache_dir();
  std::uintmax_t freed = 0;
  std::size_t n = 0;
  for (const Entry& e : entries(dir)) {
    if (e.kind != Entry::Kind::leftover && !all && e.idle_days < unused_days) continue;
    std::error_code ec;
    if (fs::remove(e.path, ec)) freed += e.bytes, ++n;
  }
  fmt::print("{}: removed {} files, {:.1f} MB\n", dir.string(), n, freed / 1048576.0);
}

}  // namespace

void add_cache_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("cache", "the compiled models of the model cache and the records of model files ($KANEGEN_CACHE_DIR)");
  cmd->require_subcommand(1);
  cmd->add_subcommand("list", "every file of the cache: size, last use")->callback(list);
  auto days = std::make_shared<double>(30.0);
  auto all = std::make_shared<bool>(false);
  CLI::App* c = cmd->add_subcommand("clean", "remove models and records unused for a while and what unfinished compiles left");
  c->add_option("--unused-days", *days, "remove models not used for this many days (default 30)")->check(CLI::NonNegativeNumber);
  c->add_flag("--all", *all, "remove every model and record");
  c->callback([days, all]() { clean(*days, *all); });
}

}  // namespace kanegen::cli
