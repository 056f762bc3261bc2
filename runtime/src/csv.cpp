#include "kanegen/csv.h"

#include <cstdio>
#include <stdexcept>

#include <unistd.h>

#include <fmt/format.h>

namespace kanegen {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), tmp_(fmt::format("{}.partial.{}", path, static_cast<long>(::getpid()))), ncol_(columns.size()) {
  f_ = std::fopen(tmp_.c_str(), "w");
  if (!f_) throw std::runtime_error(fmt::format("{}: cannot write", path));
  std::string h;
  for (size_t i = 0; i < columns.size(); ++i) h += (i ? "," : "") + columns[i];
  fmt::print(f_, "{}\n", h);
}

CsvWriter::~CsvWriter() {
  if (f_) {
    std::fclose(f_);
    std::remove(tmp_.c_str());
  }
}

void CsvWriter::row(const std::vector<double>& v) {
  if (v.size() != ncol_) throw std::invalid_argument(fmt::format("CsvWriter: row has {} values, header {}", v.size(), ncol_));
  std::string line;
  for (size_t i = 0; i < v.size(); ++i) line += fmt::format(i ? ",{}" : "{}", v[i]);  // shortest round-trip decimal
  fmt::print(f_, "{}\n", line);
}

void CsvWriter::close() { close_as(path_); }

void CsvWriter::close_as(const std::string& path) {
  if (!f_) return;
  bool ok = std::fflush(f_) == 0;
  ok = std::fclose(f_) == 0 && ok;
  f_ = nullptr;
  if (!ok || std::rename(tmp_.c_str(), path.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(fmt::format("{}: cannot write", path));
  }
}

}  // namespace kanegen
