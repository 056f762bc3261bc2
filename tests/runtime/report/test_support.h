// the report tests' fixtures: a fresh folder per test and files written into it
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kanegen/report/document.h"

namespace kanegen::report::test {

// a fresh, empty folder named after the running test
inline std::string fresh_folder() {
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / "kanegen_report_test" / (std::string(t->test_suite_name()) + "." + t->name());
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

inline void write(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
}

// a JSON array of numbers as doubles
inline std::vector<double> numbers(const Json& a) { return a.get<std::vector<double>>(); }

}  // namespace kanegen::report::test
