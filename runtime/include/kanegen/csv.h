// kanegen runtime: CSV output of time series (header row, `time` first).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace kanegen {

// writes to `path` through a temporary file renamed on close, so a failed run leaves no partial file
class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);  // throws on failure
  ~CsvWriter();  // an unclosed writer removes its temporary file
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void row(const std::vector<double>& values);  // (columns), each the shortest decimal that reads back exactly
  void close();                                 // flush and move into place; throws on failure
  void close_as(const std::string& path);       // the same, to another path (e.g. what a failed run kept)

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  size_t ncol_ = 0;
};

}  // namespace kanegen
