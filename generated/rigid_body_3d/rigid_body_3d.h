// generated from models/rigid_body_3d/rigid_body_3d.toml by kanegen 0.1.0 — do not edit.
// Regenerate with: kanegen generate models/rigid_body_3d/rigid_body_3d.toml -o DIR (the build does this when the model changes).
#pragma once

#include "kanegen/model_abi.h"

// the model rigid_body_3d: sizes, names and functions (see kanegen/model_abi.h)
extern "C" const kanegen_model_abi* kanegen_model_rigid_body_3d(void);
