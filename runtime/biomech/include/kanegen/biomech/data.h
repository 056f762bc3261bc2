// kanegen biomech: loading the subject's parameter files (models/drop_jump/data/*.toml) with toml++.
// Every error is a BiomechDataError whose message reads "file:line:col: what".
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "kanegen/biomech/activation.h"
#include "kanegen/biomech/contact.h"
#include "kanegen/biomech/generators.h"
#include "kanegen/biomech/passive.h"

namespace kanegen::biomech {

class BiomechDataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// torque_generators.toml: the fifteen generators (Tables 5.5, 5.7-5.10, 6.1-6.12)
GeneratorSet load_torque_generators(const std::string& path);

// activation_appendix5.toml: one profile per generator of `set`, returned in the set's order
struct ActivationSet {
  std::vector<ActivationQuinticYeadonHiley2000> profiles;  // (n)
  std::vector<bool> placeholder;                           // (n) true where the file marks a made-up row
};
ActivationSet load_activations(const std::string& path, const GeneratorSet& set);

// ground_contact.toml: Table 7.10 foot-ground parameters and the formulation options
struct FootContactParams {
  ContactVertical toe_mtp;   // toe and MTP (shared)
  ContactVertical heel;      // heel (separate, §5.4.4)
  ContactHorizontal horizontal;
  ContactOptions options;
  bool reanchor_each_touch = false;
};
FootContactParams load_ground_contact(const std::string& path);

// the same parsers on in-memory text (`name` is used in messages); for tests and embedding
GeneratorSet parse_torque_generators(const std::string& text, const std::string& name);
ActivationSet parse_activations(const std::string& text, const std::string& name, const GeneratorSet& set);
FootContactParams parse_ground_contact(const std::string& text, const std::string& name);

}  // namespace kanegen::biomech
