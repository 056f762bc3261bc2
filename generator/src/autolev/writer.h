// Autolev listings: the resolved listing written as a kanegen model file (TOML), with the
// listing's place of every line so that an error in the model can be reported in the listing.
#pragma once

#include <string>
#include <vector>

#include "autolev/listing.h"

namespace kanegen::gen::autolev {

struct WrittenModel {
  std::string toml;
  std::vector<Where> origin;  // origin[i]: where in the listing line i + 1 of the TOML comes from
};

WrittenModel write_model(Listing& l);

}  // namespace kanegen::gen::autolev
