// kanegen cache list | clean [--unused-days N] [--all]: the compiled models of the model cache
// (jit.h). A library's modification time is its last use: loading it from the cache touches it.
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
  bool library = false;  // a compiled model; otherwise what a failed or killed compile left
};

std::vector<Entry> entries(const fs::path& dir) {
  std::vector<Entry> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  const auto now = fs::file_time_type::clock::now();
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    Entry x{e.path(), e.file_size(ec), 0, false};
    x.idle_days = std::chrono::duration<double>(now - e.last_write_time(ec)).count() / 86400.0;
    // "<name>-<16 hex digits>.so" is a library; "<name>-<hash>.<pid>.{cpp,so,log}" a leftover
    const std::string stem = e.path().stem().string();
    x.library = e.path().extension() == ".so" && stem.find('.') == std::string::npos;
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
    fmt::print("{:<60} {:>8.1f} kB  {}\n", e.path.filename().string(), e.bytes / 1024.0,
               e.library ? fmt::format("used {:.1f} days ago", e.idle_days) : "left by an unfinished compile");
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
    if (e.library && !all && e.idle_days < unused_days) continue;
    std::error_code ec;
    if (fs::remove(e.path, ec)) freed += e.bytes, ++n;
  }
  fmt::print("{}: removed {} files, {:.1f} MB\n", dir.string(), n, freed / 1048576.0);
}

}  // namespace

void add_cache_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("cache", "the compiled models of the model cache ($KANEGEN_CACHE_DIR)");
  cmd->require_subcommand(1);
  cmd->add_subcommand("list", "every file of the cache: size, last use")->callback(list);
  auto days = std::make_shared<double>(30.0);
  auto all = std::make_shared<bool>(false);
  CLI::App* c = cmd->add_subcommand("clean", "remove models unused for a while and what unfinished compiles left");
  c->add_option("--unused-days", *days, "remove models not used for this many days (default 30)")->check(CLI::NonNegativeNumber);
  c->add_flag("--all", *all, "remove every model");
  c->callback([days, all]() { clean(*days, *all); });
}

}  // namespace kanegen::cli
