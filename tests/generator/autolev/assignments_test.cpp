// Autolev assignments: FORCE_P> = and +=, matrices as named elements, the derivative of a named
// quantity as written.
#include <gtest/gtest.h>

#include "read_listing.h"

namespace kanegen::gen::autolev {
namespace {

TEST(AutolevAssignments, ForceAssignmentAddsOrReplaces) {
  auto l = read_listing(kPendulum + "points p\nforce_p> += a1>\nforce_p> += 2*a1>\n");
  EXPECT_EQ(l->loads.size(), 2u);
  l = read_listing(kPendulum + "points p\nforce_p> += a1>\nforce_p> = 2*a1>\n");
  ASSERT_EQ(l->loads.size(), 1u);
  EXPECT_TRUE(l->loads[0].v.at(1)[0].is_equal(ex(2)));
}

TEST(AutolevAssignments, MatricesAreNamedElements) {
  auto l = read_listing("constants a, b\nX = [a; 2*b]\nY = [a, b; b, a]\nencode X\n");
  EXPECT_TRUE(l->scalar("X_2")->value.is_equal(2 * l->scalar("b")->sym));
  EXPECT_TRUE(l->scalar("Y_2_1")->value.is_equal(l->scalar("b")->sym));
  ASSERT_EQ(l->outputs.size(), 2u);
  EXPECT_EQ(l->outputs[1].first, "X_2");
}

TEST(AutolevAssignments, TheDerivativeOfANamedQuantityAsWritten) {
  auto l = read_listing(kPendulum + "specified s'\ns = l*q\ns' = 3*u\n");
  const Scalar* d = l->scalar("s_dt");
  ASSERT_TRUE(d && d->assigned);
  EXPECT_TRUE(d->value.is_equal(3 * l->scalar("u")->sym));
}

}  // namespace
}  // namespace kanegen::gen::autolev
