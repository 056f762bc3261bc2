// generated from models/hopper/hopper.toml by kanegen 0.1.0 — do not edit.
// Regenerate with: kanegen generate models/hopper/hopper.toml -o DIR (the build does this when the model changes).
#pragma once

#include "kanegen/model_abi.h"

// the model hopper: sizes, names and functions (see kanegen/model_abi.h)
extern "C" const kanegen_model_abi* kanegen_model_hopper(void);
