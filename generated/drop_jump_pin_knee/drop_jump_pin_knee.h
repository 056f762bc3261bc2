// generated from models/drop_jump/pin_knee.toml by kanegen 0.1.0 — do not edit.
// Regenerate with: kanegen generate models/drop_jump/pin_knee.toml -o DIR (the build does this when the model changes).
#pragma once

#include "kanegen/model_abi.h"

// the model drop_jump_pin_knee: sizes, names and functions (see kanegen/model_abi.h)
extern "C" const kanegen_model_abi* kanegen_model_drop_jump_pin_knee(void);
