#include "kanegen/loader.h"

#include <dlfcn.h>

#include <stdexcept>

namespace kanegen {

std::shared_ptr<ModelLibrary> ModelLibrary::open(const std::string& path) {
  std::shared_ptr<ModelLibrary> lib(new ModelLibrary());
  lib->path_ = path;
  lib->handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib->handle_) throw std::runtime_error(std::string("cannot load model library: ") + dlerror());
  void* sym = dlsym(lib->handle_, KANEGEN_MODEL_ENTRY_SYMBOL);
  if (!sym) throw std::runtime_error(path + ": not a kanegen model library (no '" KANEGEN_MODEL_ENTRY_SYMBOL "' symbol)");
  lib->abi_ = reinterpret_cast<kanegen_model_entry_fn>(sym)();
  return lib;
}

ModelLibrary::~ModelLibrary() {
  if (handle_) dlclose(handle_);
}

}  // namespace kanegen
