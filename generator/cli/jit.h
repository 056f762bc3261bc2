// kanegen CLI: build a model for running: generate its C++, compile it to a shared object in a
// cache (keyed by the hash of the generated source), load it.
#pragma once

#include <memory>
#include <string>

#include "kanegen/gen/pipeline.h"
#include "kanegen/loader.h"
#include "kanegen/model.h"

namespace kanegen::cli {

struct RunnableModel {
  gen::GeneratedModel generated;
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
// generate + compile + load a model file (throws gen::ModelError for model errors)
RunnableModel load_runnable_model(const std::string& model_path);

}  // namespace kanegen::cli
