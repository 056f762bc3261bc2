// examples/bicycle: derive the Whipple bicycle from its model file, linearise it about upright
// straight running and write OUTDIR/benchmark.json: M, C1, K0, K2 (Meijaard et al. 2007, rows and
// columns roll, steer), the weave and capsize speeds and the eigenvalues at v = 0 ... 10 m/s.
//   kanegen_bicycle_benchmark MODEL.toml OUTDIR
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "benchmark_form.h"
#include "kanegen/atomic_file.h"
#include "kanegen/gen/constraints.h"
#include "kanegen/gen/pipeline.h"

namespace {

std::string num(double v) { return fmt::format("{:.17g}", v); }
std::string mat(const kanegen::bicycle::Mat2& m) {
  return fmt::format("[[{}, {}], [{}, {}]]", num(m[0][0]), num(m[0][1]), num(m[1][0]), num(m[1][1]));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace kanegen;
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s MODEL.toml OUTDIR\n", argv[0]);
    return 2;
  }
  try {
    auto t0 = std::chrono::steady_clock::now();
    gen::System s = gen::build_system(gen::load_model_spec(argv[1]));
    gen::Equations eq = gen::kanes_method(s);
    gen::reduce_to_independent_speeds(s, eq);
    double derive = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bicycle::BenchmarkForm f = bicycle::benchmark_form(s, eq);
    double vw = bicycle::weave_speed(f), vc = bicycle::capsize_speed(f);
    std::string eig;
    for (int k = 0; k <= 20; ++k) {
      double v = 0.5 * k;
      std::string row;
      for (const auto& l : bicycle::eigenvalues(f, v))
        row += fmt::format("{}[{}, {}]", row.empty() ? "" : ", ", num(l.real()), num(l.imag()));
      eig += fmt::format("{}    {{\"v\": {}, \"values\": [{}]}}", k ? ",\n" : "", num(v), row);
    }
    std::string json = "{\n";
    json += "  \"M\": " + mat(f.M) + ",\n  \"C1\": " + mat(f.C1) + ",\n";
    json += "  \"K0\": " + mat(f.K0) + ",\n  \"K2\": " + mat(f.K2) + ",\n";
    json += fmt::format("  \"weave_speed_m_s\": {},\n  \"capsize_speed_m_s\": {},\n", num(vw), num(vc));
    json += "  \"eigenvalues\": [\n" + eig + "\n  ],\n";
    json += fmt::format("  \"seconds\": {{\"derive\": {}, \"linearize\": {}}}\n}}\n", num(derive),
                        num(f.linearize_seconds));
    std::filesystem::create_directories(argv[2]);
    write_file_atomically((std::filesystem::path(argv[2]) / "benchmark.json").string(), json);
    fmt::print("M  {}\nC1 {}\nK0 {}\nK2 {}\nweave speed {:.14f} m/s, capsize speed {:.14f} m/s\n"
               "derive {:.3f} s, two linearisations {:.3f} s\n",
               mat(f.M), mat(f.C1), mat(f.K0), mat(f.K2), vw, vc, derive, f.linearize_seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
