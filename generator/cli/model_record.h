// kanegen CLI: the model cache's record of a model file (jit.h): what loading needs from its
// derivation (the compiled library, the name, the values) and the content hash of every file the
// derivation read, so that a model file whose files are unchanged loads without being derived.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kanegen::cli {

struct ModelRecord {
  std::string library;  // the compiled model's file name in the cache
  std::string name;
  std::vector<double> p_defaults, q_initial, u_initial;
  std::vector<std::string> warnings;                        // of the derivation (an Autolev import)
  std::vector<std::pair<std::string, std::string>> files;  // absolute path, content hash
};

// the record of model_path in the cache folder dir, for a kanegen and toolchain of this identity
std::string record_path(const std::string& dir, const std::string& model_path, const std::string& identity);

// the record at path when every file it lists still has its hash; nothing when it is missing,
// unreadable or stale
std::optional<ModelRecord> read_current_record(const std::string& path);

// written atomically; a record whose values are not all finite is not written (JSON holds none)
void write_record(const std::string& path, const ModelRecord& r);

// the content hash of a file (codegen's text hash); nothing when it cannot be read
std::optional<std::string> file_hash(const std::string& path);

}  // namespace kanegen::cli
