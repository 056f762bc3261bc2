// The importer on mutated listings: characters and lines deleted, inserted, swapped, numbers made
// extreme; strict and --permissive. Every import either succeeds or stops with a ModelError located in the listing (a line
// of it, a column >= 1) that shows no library internals; nothing crashes, nothing hangs.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "kanegen/gen/autolev.h"

namespace kanegen::gen {
namespace {

const std::string kListings = std::string(KANEGEN_SOURCE_DIR) + "/tests/generator/autolev/listings/";
// the mutated listings are read as if they stood with the others (so that macro files are found)
const std::string kPath = kListings + "fuzz.al";

std::string listing(const std::string& name) {
  std::ifstream in(kListings + name + ".al");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (auto& l : lines) s += l + "\n";
  return s;
}

std::string mutated(const std::string& text, std::mt19937& rng) {
  static const std::string chars = " ()[]{},=>'+-*/^;:&%#\t\nA1_.0e";
  static const std::vector<std::string> words = {"1e999", "0", "-", "q1''''", "N>", "0>", "dt(", ")", "zero",
                                                 "simprot(n, n, 3, q)", "[", "1/0", "2^99999", "x{1:5000, 1:5000}"};
  std::string s = text;
  int edits = 1 + static_cast<int>(rng() % 3);
  for (int k = 0; k < edits && !s.empty(); ++k) {
    size_t at = rng() % s.size();
    switch (rng() % 6) {
      case 0:
        s.erase(at, 1 + rng() % 4);
        break;
      case 1:
        s.insert(at, 1, chars[rng() % chars.size()]);
        break;
      case 2:
        s.insert(at, words[rng() % words.size()]);
        break;
      default: {
        auto lines = lines_of(s);
        size_t a = rng() % lines.size(), b = rng() % lines.size();
        int op = static_cast<int>(rng() % 3);
        if (op == 0) std::swap(lines[a], lines[b]);
        else if (op == 1) lines.erase(lines.begin() + static_cast<long>(a));
        else lines.insert(lines.begin() + static_cast<long>(a), lines[b]);
        s = joined(lines);
      }
    }
  }
  return s;
}

TEST(AutolevFuzz, MutatedListingsImportOrStopWithALocatedError) {
  std::mt19937 rng(20261218);
  int imported = 0, refused = 0;
  for (const char* name : {"declarations", "body_rates", "planar_walker"}) {
    const std::string original = listing(name);
    ASSERT_FALSE(original.empty()) << name;
    for (int n = 0; n < 600; ++n) {
      std::string text = mutated(original, rng);
      int lines = static_cast<int>(lines_of(text).size());
      auto t0 = std::chrono::steady_clock::now();
      try {
        // every other one with --permissive, which leaves statements out
        AutolevImport im = import_autolev_from_string(text, kPath, AutolevOptions{n % 2 == 1});
        // every warning names a line and column of the listing
        for (const auto& w : im.warnings) {
          int line = 0, column = 0;
          EXPECT_EQ(std::sscanf(w.c_str() + kPath.size(), ":%d:%d:", &line, &column), 2) << w;
          EXPECT_GE(line, 1) << w;
          EXPECT_GE(column, 1) << w;
        }
        imported_model_spec(im);
        ++imported;
      } catch (const ModelError& e) {
        ++refused;
        std::string what = e.what();
        EXPECT_EQ(e.where().file, kPath) << what << "\n--- listing ---\n" << text;
        EXPECT_GE(e.where().line, 1) << what << "\n--- listing ---\n" << text;
        EXPECT_LE(e.where().line, lines + 1) << what << "\n--- listing ---\n" << text;
        EXPECT_GE(e.where().column, 1) << what << "\n--- listing ---\n" << text;
        EXPECT_EQ(what.find("GiNaC"), std::string::npos) << what;
        EXPECT_EQ(what.find("::"), std::string::npos) << what;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "not a located error: " << e.what() << "\n--- listing ---\n" << text;
      }
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      EXPECT_LT(s, 10.0) << "slow import\n--- listing ---\n" << text;
    }
  }
  std::printf("%d mutated listings imported, %d refused\n", imported, refused);
  // both outcomes occur: the mutations are neither all harmless nor all fatal
  EXPECT_GT(imported, 100);
  EXPECT_GT(refused, 400);
}

}  // namespace
}  // namespace kanegen::gen
