// Autolev listings: what is known once the whole listing is read. The kinematic equations pair
// coordinates with speeds, the derivatives of named quantities are formed, and each point's
// velocity and acceleration as written are compared with the time derivatives of its position.
#pragma once

#include "autolev/listing.h"

namespace kanegen::gen::autolev {

void resolve(Listing& l);

// a numeric value of e at seeded random values of every free symbol (named quantities evaluated)
double numeric_value(Listing& l, const ex& e, int seed);

}  // namespace kanegen::gen::autolev
