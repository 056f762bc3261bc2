// kanegen CLI: build a model for running: generate its C++, compile it to a shared object in a
// cache (keyed by the hash of the generated source), load it. The cache also keeps a record of
// each model file loaded (model_record.h): while none of the files it read has changed, and
// kanegen is the same program, the model loads from its record without being derived again.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "kanegen/gen/pipeline.h"
#include "kanegen/loader.h"
#include "kanegen/model.h"

namespace kanegen::cli {

struct RunnableModel {
  std::optional<gen::GeneratedModel> generated;  // the derivation; none when loaded from a record
  std::shared_ptr<ModelLibrary> library;
  std::unique_ptr<Model> model;
};

// the cache folder: $KANEGEN_CACHE_DIR, else $XDG_CACHE_HOME/kanegen, else ~/.cache/kanegen
std::string cache_dir();

// compile a generated source (if not cached) and load it; throws std::runtime_error with the
// compiler's message on failure
std::shared_ptr<ModelLibrary> compile_and_load(const std::string& source, const std::string& name);

// compile + load generated equations
RunnableModel make_runnable(gen::GeneratedModel generated);
// whether the caller needs the derived equations (RunnableModel::generated), or only the model
enum class Equations { not_needed, needed };

// generate + compile + load a model file (throws gen::ModelError for model errors); with
// Equations::not_needed it loads from the model's record when that is current
RunnableModel load_runnable_model(const std::string& model_path, Equations equations = Equations::not_needed);

}  // namespace kanegen::cli
