// kanegen generator: Autolev listing (.al) -> kanegen model file (TOML text).
//
// The import reproduces the listing as written: its kinematics (SIMPROT orientations, position
// vectors, V2PTS/A2PTS and DT velocities), its loads and its named quantities. Where the listing's
// velocity of a point is not the time derivative of its position (V2PTS over a varying distance),
// the point gets the listing's velocity and acceleration explicitly, with a warning. What kanegen
// cannot reproduce is an error: constraints always; unknown commands and statements that leave the
// equations of motion alone (linearisation, matrix elements) unless permissive, which makes them
// warnings. The parts live in generator/src/autolev/ (lexer, parser, algebra, semantics, writer).
#pragma once

#include <string>
#include <vector>

#include "kanegen/gen/spec.h"

namespace kanegen::gen {

struct AutolevOptions {
  bool permissive = false;  // unknown commands and unused statements are warnings, not errors
};

struct AutolevImport {
  std::string listing;                // the listing's path
  std::string toml;                   // the model file
  std::vector<std::string> warnings;  // "file:line:col: what" (ignored or changed), in the listing's order
  std::vector<SourceLoc> origin;      // origin[i]: the listing's place of line i + 1 of toml
};

// an import that stops: the error, and the warnings reported before it (what() has both, the
// warnings first as "warning: file:line:col: what" lines)
class AutolevError : public ModelError {
 public:
  AutolevError(const SourceLoc& where, const std::string& what, std::vector<std::string> warnings);
  const std::vector<std::string>& warnings() const { return warnings_; }
  const char* what() const noexcept override { return full_.c_str(); }

 private:
  std::vector<std::string> warnings_;
  std::string full_;
};

// translate a listing; throws AutolevError ("file:line:col: what") when it cannot be translated
AutolevImport import_autolev(const std::string& path, const AutolevOptions& options = {});
AutolevImport import_autolev_from_string(const std::string& text, const std::string& virtual_path,
                                         const AutolevOptions& options = {});

// the model of an import, validated; an error in it is reported at the listing's place it comes from
ModelSpec imported_model_spec(const AutolevImport& im);

// true when path ends in .al (any case)
bool is_autolev_file(const std::string& path);

}  // namespace kanegen::gen
