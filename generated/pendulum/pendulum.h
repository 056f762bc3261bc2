// generated from models/pendulum/pendulum.toml by kanegen 0.1.0 — do not edit.
// Regenerate with: kanegen generate models/pendulum/pendulum.toml -o DIR (the build does this when the model changes).
#pragma once

#include "kanegen/model_abi.h"

// the model pendulum: sizes, names and functions (see kanegen/model_abi.h)
extern "C" const kanegen_model_abi* kanegen_model_pendulum(void);
