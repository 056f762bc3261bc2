// kanegen runtime: load a generated model compiled as a shared object.
#pragma once

#include <memory>
#include <string>

#include "kanegen/model_abi.h"

namespace kanegen {

class ModelLibrary {
 public:
  // dlopen `path` and look up the `kanegen_model` entry; throws std::runtime_error with dlerror()
  static std::shared_ptr<ModelLibrary> open(const std::string& path);
  ~ModelLibrary();
  ModelLibrary(const ModelLibrary&) = delete;
  ModelLibrary& operator=(const ModelLibrary&) = delete;

  const kanegen_model_abi* abi() const { return abi_; }
  const std::string& path() const { return path_; }

 private:
  ModelLibrary() = default;
  void* handle_ = nullptr;
  const kanegen_model_abi* abi_ = nullptr;
  std::string path_;
};

}  // namespace kanegen
