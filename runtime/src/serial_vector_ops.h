// kanegen runtime: the serial N_Vector operations CVODE calls most, compiled with the runtime.
// Debian's SUNDIALS 6.4 libraries are built without optimisation: each loop of a serial vector
// operation keeps its sum and index in memory, and those operations were a quarter of a drop jump's
// simulation. These do the same arithmetic in the same order (the special cases of SUNDIALS'
// N_VLinearSum and N_VScale included), so results are bitwise SUNDIALS' own.
#pragma once

#include <nvector/nvector_serial.h>

namespace kanegen::detail {

// replace the operations of the serial vector v; vectors CVODE clones from v inherit them
void use_compiled_serial_ops(N_Vector v);

}  // namespace kanegen::detail
