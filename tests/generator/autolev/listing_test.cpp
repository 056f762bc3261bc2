// Autolev listing: frame origins and mass centres as points, names declared twice, the chain
// rule of time derivatives over motion variables and named quantities.
#include <gtest/gtest.h>

#include "read_listing.h"

namespace kanegen::gen::autolev {
namespace {

TEST(AutolevListing, FrameOriginsAndMassCentresArePoints) {
  auto l = read_listing(kPendulum + "points p\np_no_ao> = l*a1>\np_ao_p> = l*a2>\n");
  ASSERT_EQ(l->points.size(), 3u);  // no, ao, p
  EXPECT_EQ(l->points[l->root].name, "no");  // the newtonian origin is fixed in n
  EXPECT_TRUE(l->vel.at(l->root).v.empty());
  EXPECT_EQ(l->points[l->bodies[0].point].name, "ao");
}

TEST(AutolevListing, ANameDeclaredTwice) {
  auto l = read_listing("constants a\nconstants a\n");
  ASSERT_EQ(l->warnings.size(), 1u);
  EXPECT_EQ(l->warnings[0].at.line, 2);
  expect_error("newtonian n\nbodies a\nframes a\n", "s.al:3:8", "'a' is declared twice");
}

TEST(AutolevListing, TimeDerivativesFollowTheChainRule) {
  // d/dt (k q^2 + x) = 2 k q q' + x_dt, with x a named quantity whose derivative is formed later
  auto l = read_listing("motionvariables' q'\nconstants k\nx = k*q\n");
  const Scalar& q = *l->scalar("q");
  ex d = l->dt(l->scalar("k")->sym * GiNaC::pow(q.sym, 2) + l->scalar("x")->sym);
  ex expected = 2 * l->scalar("k")->sym * q.sym * q.d1 + l->scalar("x_dt")->sym;
  EXPECT_TRUE((d - expected).expand().is_zero()) << d;
  EXPECT_EQ(l->dt_pending, std::vector<std::string>{"x"});
  EXPECT_TRUE(l->dt(l->t).is_equal(ex(1)));
}

}  // namespace
}  // namespace kanegen::gen::autolev
