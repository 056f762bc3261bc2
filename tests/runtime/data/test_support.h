// helpers shared by the reader tests: error messages, deterministic fuzzing, temporary files
#ifndef KANEGEN_TESTS_DATA_TEST_SUPPORT_H
#define KANEGEN_TESTS_DATA_TEST_SUPPORT_H

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "kanegen/data/channel_table.h"

namespace kanegen_test {

// the DataError message `f` throws, or "(no error)"
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const kanegen::data::DataError& e) {
    return e.what();
  }
  return "(no error)";
}

// every copy of `original` cut at each of up to `cuts` evenly spread lengths, and `flips`
// copies with 1 to 4 bytes replaced by random ones (fixed seed); `read` must succeed or throw
// DataError. Returns how many copies were rejected with DataError.
inline int fuzz(const std::vector<std::uint8_t>& original, std::size_t cuts, std::size_t flips,
                const std::function<void(const std::vector<std::uint8_t>&)>& read) {
  int rejected = 0;
  const auto attempt = [&](const std::vector<std::uint8_t>& bytes, const std::string& what) {
    try {
      read(bytes);
    } catch (const kanegen::data::DataError&) {
      ++rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << what << ": threw a non-DataError exception: " << e.what();
    }
  };
  const std::size_t step = original.size() / cuts + 1;
  for (std::size_t n = 0; n < original.size(); n += step)
    attempt(std::vector<std::uint8_t>(original.begin(), original.begin() + static_cast<std::ptrdiff_t>(n)),
            "cut at " + std::to_string(n));
  std::mt19937 rng(20240611u);
  std::uniform_int_distribution<std::size_t> where(0, original.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255), count(1, 4);
  for (std::size_t k = 0; k < flips; ++k) {
    auto bytes = original;
    const int n = count(rng);
    std::string what = "flip";
    for (int i = 0; i < n; ++i) {
      const std::size_t at = where(rng);
      bytes[at] = static_cast<std::uint8_t>(byte(rng));
      what += " " + std::to_string(at);
    }
    attempt(bytes, what);
  }
  return rejected;
}

inline std::vector<std::uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }
inline std::string string_of(const std::vector<std::uint8_t>& b) { return {b.begin(), b.end()}; }

// a file under the test's temporary directory holding `text`; returns its path
inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = KANEGEN_DATA_TEST_TMP;
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// directory of the real recordings, or "" when absent
inline std::string real_dir() {
  const std::string dir = std::string(KANEGEN_SHARED_DIR) + "/data/real";
  return std::filesystem::is_directory(dir) ? dir : "";
}

}  // namespace kanegen_test

#define KANEGEN_NEED_REAL_DATA(dir)                                                                        \
  const std::string dir = kanegen_test::real_dir();                                                        \
  if (dir.empty()) GTEST_SKIP() << "real recordings not found at " KANEGEN_SHARED_DIR "/data/real (set " \
                                   "KANEGEN_SHARED_DIR to the reference material)"

#endif
