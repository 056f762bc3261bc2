// kanegen generator: the three stages in one call, and writing their output.
//   model file -> ModelSpec (spec.h) -> System (system.h) -> Equations (kane.h)
//   -> EquationDerivatives (derivatives.h) -> C++ (codegen.h)
#pragma once

#include <string>
#include <vector>

#include "kanegen/gen/codegen.h"
#include "kanegen/gen/derivatives.h"
#include "kanegen/gen/kane.h"
#include "kanegen/gen/spec.h"
#include "kanegen/gen/system.h"

namespace kanegen::gen {

struct GeneratedModel {
  ModelSpec spec;
  System system;
  Equations equations;
  EquationDerivatives derivatives;
  GeneratedCode code;
  double derive_seconds = 0;  // spec + system + Kane
  double differentiate_seconds = 0;  // the Jacobians' derivatives
  double emit_seconds = 0;    // CSE + printing
  std::vector<std::string> warnings;  // of an Autolev import
};

// a model file (.toml) or an Autolev listing (.al, imported in memory; its warnings in *warnings)
ModelSpec load_any_model_spec(const std::string& model_path, std::vector<std::string>* warnings = nullptr);

// model_path: a model file (.toml) or an Autolev listing (.al, imported in memory)
// source_root: when not empty, the banner names the model file relative to it
// name: when not empty, replaces the model's own name (a C identifier)
GeneratedModel generate_model(const std::string& model_path, const std::string& source_root = "",
                              const std::string& name = "", bool derivatives = true);
// derivatives: also the first derivatives for the implicit integrator (derivatives.h); without them
// simulations form their Jacobians by difference quotients
GeneratedModel generate_model_from_spec(const ModelSpec& spec, const std::string& source_label, bool derivatives = true);

// write <dir>/<name>.h and <dir>/<name>.cpp (and a Makefile-style depfile listing every model
// file read, when depfile is not empty); each file is written to a temporary and renamed, so an
// error leaves no partial output
void write_generated(const GeneratedModel& model, const std::string& dir, const std::string& depfile = "");

}  // namespace kanegen::gen
