// The compiled serial vector operations against SUNDIALS' own: bitwise the same results for every
// case of N_VLinearSum and N_VScale (the special coefficients, z aliasing x or y) and for the norms
// and elementwise operations CVODE calls.
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "serial_vector_ops.h"

namespace {

class SerialVectorOps : public ::testing::Test {
 protected:
  static constexpr sunindextype kN = 57;
  void SetUp() override {
    SUNContext_Create(nullptr, &sun_);
    for (N_Vector* v : {&x_, &y_, &w_, &z_}) *v = N_VNew_Serial(kN, sun_);
    fast_ = N_VNew_Serial(kN, sun_);
    kanegen::detail::use_compiled_serial_ops(fast_);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3, 3);
    for (N_Vector v : {x_, y_, w_}) {
      for (sunindextype i = 0; i < kN; ++i) NV_Ith_S(v, i) = u(rng) * std::pow(10.0, u(rng));
    }
    NV_Ith_S(x_, 5) = 0.0;  // a zero for the inverse test
  }
  void TearDown() override {
    for (N_Vector v : {x_, y_, w_, z_, fast_}) N_VDestroy(v);
    SUNContext_Free(&sun_);
  }
  // a copy of v whose operations are the compiled ones
  N_Vector fast_copy(N_Vector v) {
    N_Vector c = N_VClone(fast_);
    std::memcpy(NV_DATA_S(c), NV_DATA_S(v), kN * sizeof(double));
    return c;
  }
  static void expect_bitwise(N_Vector a, N_Vector b, const char* what) {
    EXPECT_EQ(std::memcmp(NV_DATA_S(a), NV_DATA_S(b), kN * sizeof(double)), 0) << what;
  }
  SUNContext sun_ = nullptr;
  N_Vector x_ = nullptr, y_ = nullptr, w_ = nullptr, z_ = nullptr, fast_ = nullptr;
};

TEST_F(SerialVectorOps, ClonesInheritTheOperations) {
  N_Vector c = N_VClone(fast_);
  EXPECT_EQ(c->ops->nvlinearsum, fast_->ops->nvlinearsum);
  EXPECT_NE(c->ops->nvlinearsum, x_->ops->nvlinearsum);
  N_VDestroy(c);
}

TEST_F(SerialVectorOps, LinearSumEveryCaseAsSundials) {
  const double cs[] = {1.0, -1.0, 0.0, 0.37, -2.5};
  for (double a : cs) {
    for (double b : cs) {
      for (int alias = 0; alias < 3; ++alias) {  // z separate, z = x, z = y
        N_Vector sx = N_VClone(x_), sy = N_VClone(y_), sz = N_VClone(x_);
        N_VScale_Serial(1.0, x_, sx);
        N_VScale_Serial(1.0, y_, sy);
        N_VConst_Serial(0.0, sz);
        N_Vector fx = fast_copy(x_), fy = fast_copy(y_), fz = fast_copy(sz);
        N_Vector s_out = alias == 1 ? sx : alias == 2 ? sy : sz, f_out = alias == 1 ? fx : alias == 2 ? fy : fz;
        N_VLinearSum_Serial(a, sx, b, sy, s_out);
        N_VLinearSum(a, fx, b, fy, f_out);
        expect_bitwise(s_out, f_out, "linear sum");
        for (N_Vector v : {sx, sy, sz, fx, fy, fz}) N_VDestroy(v);
      }
    }
  }
}

TEST_F(SerialVectorOps, ScaleEveryCaseAsSundials) {
  for (double c : {1.0, -1.0, 0.0, 0.37}) {
    N_Vector fx = fast_copy(x_), fz = fast_copy(z_);
    N_VScale_Serial(c, x_, z_);
    N_VScale(c, fx, fz);
    expect_bitwise(z_, fz, "scale");
    N_Vector sx = N_VClone(x_);
    N_VScale_Serial(1.0, x_, sx);
    N_VScale_Serial(c, sx, sx);
    N_VScale(c, fx, fx);
    expect_bitwise(sx, fx, "scale in place");
    for (N_Vector v : {fx, fz, sx}) N_VDestroy(v);
  }
}

TEST_F(SerialVectorOps, ReductionsAndElementwiseAsSundials) {
  N_Vector fx = fast_copy(x_), fy = fast_copy(y_), fw = fast_copy(w_), fz = fast_copy(z_);
  EXPECT_EQ(N_VWrmsNorm(fx, fw), N_VWrmsNorm_Serial(x_, w_));
  EXPECT_EQ(N_VWrmsNormMask(fx, fw, fy), N_VWrmsNormMask_Serial(x_, w_, y_));
  EXPECT_EQ(N_VWSqrSumLocal(fx, fw), N_VWSqrSumLocal_Serial(x_, w_));
  EXPECT_EQ(N_VWSqrSumMaskLocal(fx, fw, fy), N_VWSqrSumMaskLocal_Serial(x_, w_, y_));
  EXPECT_EQ(N_VDotProd(fx, fy), N_VDotProd_Serial(x_, y_));
  EXPECT_EQ(N_VMaxNorm(fx), N_VMaxNorm_Serial(x_));
  EXPECT_EQ(N_VMin(fx), N_VMin_Serial(x_));
  N_VProd_Serial(x_, y_, z_), N_VProd(fx, fy, fz), expect_bitwise(z_, fz, "prod");
  N_VDiv_Serial(x_, y_, z_), N_VDiv(fx, fy, fz), expect_bitwise(z_, fz, "div");
  N_VAbs_Serial(x_, z_), N_VAbs(fx, fz), expect_bitwise(z_, fz, "abs");
  N_VInv_Serial(y_, z_), N_VInv(fy, fz), expect_bitwise(z_, fz, "inv");
  N_VAddConst_Serial(x_, 0.3, z_), N_VAddConst(fx, 0.3, fz), expect_bitwise(z_, fz, "add constant");
  N_VCompare_Serial(0.5, x_, z_), N_VCompare(0.5, fx, fz), expect_bitwise(z_, fz, "compare");
  N_VConst_Serial(0.25, z_), N_VConst(0.25, fz), expect_bitwise(z_, fz, "constant");
  N_VConst_Serial(-1.0, z_), N_VConst(-1.0, fz);
  EXPECT_EQ(N_VInvTest(fx, fz), N_VInvTest_Serial(x_, z_));  // x has a zero
  expect_bitwise(z_, fz, "inverse test");
  for (N_Vector v : {fx, fy, fw, fz}) N_VDestroy(v);
}

}  // namespace
