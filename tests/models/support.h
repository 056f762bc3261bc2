// Test support for model tests: random states, relative comparisons, chain models built at run time.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "jit.h"
#include "kanegen/dynamics.h"
#include "kanegen/gen/pipeline.h"

namespace kanegen::testing {

// largest |a - b| relative to the largest |b| (so entries near zero are judged at the block's scale)
inline double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  double scale = std::max(b.cwiseAbs().maxCoeff(), 1e-300);
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

inline std::vector<double> random_vector(std::mt19937& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> U(lo, hi);
  std::vector<double> v(n);
  for (auto& x : v) x = U(rng);
  return v;
}

inline Eigen::Map<const Eigen::VectorXd> vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// M (nu x nu) as an Eigen matrix from Data
inline Eigen::MatrixXd mass_matrix(const Data& d) { return Eigen::MatrixXd(d.M); }

// a model written as text, generated and compiled now
struct JitModel {
  std::shared_ptr<ModelLibrary> library;
  std::unique_ptr<Model> model;
  gen::GeneratedModel generated;
};
inline JitModel jit_model(const std::string& toml, const std::string& name) {
  JitModel j;
  j.generated = gen::generate_model_from_spec(gen::load_model_spec_from_string(toml, name + ".toml"), name + ".toml");
  j.library = cli::compile_and_load(j.generated.code.source, j.generated.system.name);
  j.model = std::make_unique<Model>(j.library->abi());
  return j;
}

}  // namespace kanegen::testing
