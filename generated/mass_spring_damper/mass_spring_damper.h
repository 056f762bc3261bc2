// generated from models/mass_spring_damper/mass_spring_damper.toml by kanegen 0.1.0 — do not edit.
// Regenerate with: kanegen generate models/mass_spring_damper/mass_spring_damper.toml -o DIR (the build does this when the model changes).
#pragma once

#include "kanegen/model_abi.h"

// the model mass_spring_damper: sizes, names and functions (see kanegen/model_abi.h)
extern "C" const kanegen_model_abi* kanegen_model_mass_spring_damper(void);
