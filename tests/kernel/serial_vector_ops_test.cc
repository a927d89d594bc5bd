// The compiled vector operations (kernel/serial_vector_ops.h) against SUNDIALS' own
// serial ones: the same bits for every operation CVODE calls, every special case of the
// linear-sum coefficients and every aliasing of the output with an input.

#include "kernel/serial_vector_ops.h"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace sampleline::kernel {
namespace {

class SerialVectorOpsTest : public ::testing::Test {
 protected:
  // 2,000 entries: the size of the pile segregation state (40 x 10 cells x 5 classes).
  static constexpr sunindextype kN = 2000;

  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int k = 0; k < 3; ++k) {
      std::vector<double> v(static_cast<std::size_t>(kN));
      for (double& x : v) x = u(rng) * std::pow(10.0, u(rng));  // mixed magnitudes
      data_.push_back(v);
    }
  }
  void TearDown() override { SUNContext_Free(&ctx_); }

  // A library vector and a compiled one holding data_[k].
  N_Vector Make(int k, bool compiled) {
    N_Vector v = N_VNew_Serial(kN, ctx_);
    std::memcpy(N_VGetArrayPointer(v), data_[static_cast<std::size_t>(k)].data(),
                sizeof(double) * static_cast<std::size_t>(kN));
    if (compiled) UseCompiledSerialOps(v);
    owned_.push_back(v);
    return v;
  }
  static bool SameBits(N_Vector a, N_Vector b) {
    return std::memcmp(N_VGetArrayPointer(a), N_VGetArrayPointer(b),
                       sizeof(double) * static_cast<std::size_t>(kN)) == 0;
  }
  static bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

  void ExpectLinearSum(double a, double b) {
    // z distinct, z == x, z == y.
    for (int alias = 0; alias < 3; ++alias) {
      N_Vector x[2], y[2], z[2];
      for (int c = 0; c < 2; ++c) {
        x[c] = Make(0, c == 1);
        y[c] = Make(1, c == 1);
        z[c] = alias == 0 ? Make(2, c == 1) : alias == 1 ? x[c] : y[c];
        N_VLinearSum(a, x[c], b, y[c], z[c]);
      }
      EXPECT_TRUE(SameBits(z[0], z[1])) << "a = " << a << ", b = " << b << ", alias " << alias;
    }
  }

  ~SerialVectorOpsTest() override {
    for (N_Vector v : owned_) N_VDestroy(v);
  }

  SUNContext ctx_ = nullptr;
  std::vector<std::vector<double>> data_;
  std::vector<N_Vector> owned_;
};

TEST_F(SerialVectorOpsTest, LinearSumEverySpecialCaseSameBits) {
  // The coefficient cases of N_VLinearSum_Serial: +-1 on either side, a == b, a == -b,
  // and the general case (what CVODE's Adams steps pass).
  const double others[] = {0.37, -2.5, 1e-7};
  for (double a : {1.0, -1.0, 0.37, -2.5}) {
    for (double b : {1.0, -1.0, 0.37, -2.5, 1e-7}) ExpectLinearSum(a, b);
  }
  for (double c : others) {
    ExpectLinearSum(c, c);
    ExpectLinearSum(c, -c);
  }
}

TEST_F(SerialVectorOpsTest, ElementwiseOpsSameBits) {
  for (double c : {1.0, -1.0, 0.37}) {
    for (bool in_place : {false, true}) {
      N_Vector x[2], z[2];
      for (int k = 0; k < 2; ++k) {
        x[k] = Make(0, k == 1);
        z[k] = in_place ? x[k] : Make(1, k == 1);
        N_VScale(c, x[k], z[k]);
      }
      EXPECT_TRUE(SameBits(z[0], z[1])) << "scale " << c << (in_place ? " in place" : "");
    }
  }
  N_Vector x[2], z[2], y[2];
  for (int k = 0; k < 2; ++k) {
    x[k] = Make(0, k == 1);
    y[k] = Make(1, k == 1);
    z[k] = Make(2, k == 1);
  }
  for (int k = 0; k < 2; ++k) N_VAbs(x[k], z[k]);
  EXPECT_TRUE(SameBits(z[0], z[1])) << "abs";
  for (int k = 0; k < 2; ++k) N_VInv(x[k], z[k]);
  EXPECT_TRUE(SameBits(z[0], z[1])) << "inv";
  for (int k = 0; k < 2; ++k) N_VAddConst(x[k], 0.125, z[k]);
  EXPECT_TRUE(SameBits(z[0], z[1])) << "addconst";
  for (int k = 0; k < 2; ++k) N_VProd(x[k], y[k], z[k]);
  EXPECT_TRUE(SameBits(z[0], z[1])) << "prod";
  for (int k = 0; k < 2; ++k) N_VConst(0.3, z[k]);
  EXPECT_TRUE(SameBits(z[0], z[1])) << "const";
}

TEST_F(SerialVectorOpsTest, ReductionsSameBits) {
  N_Vector x[2], w[2];
  for (int k = 0; k < 2; ++k) {
    x[k] = Make(0, k == 1);
    w[k] = Make(1, k == 1);
  }
  EXPECT_TRUE(SameBits(N_VWrmsNorm(x[0], w[0]), N_VWrmsNorm(x[1], w[1])));
  EXPECT_TRUE(SameBits(N_VWSqrSumLocal(x[0], w[0]), N_VWSqrSumLocal(x[1], w[1])));
  EXPECT_TRUE(SameBits(N_VMaxNorm(x[0]), N_VMaxNorm(x[1])));
  // A sum in a different order would differ in the last bits for these magnitudes: the
  // check above can fail (the sum reversed is not the same number here).
  const auto& d = data_[0];
  const auto& e = data_[1];
  double forward = 0.0, backward = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) forward += (d[i] * e[i]) * (d[i] * e[i]);
  for (std::size_t i = d.size(); i-- > 0;) backward += (d[i] * e[i]) * (d[i] * e[i]);
  EXPECT_FALSE(SameBits(forward, backward));
}

// Inv runs in the widest vectors the CPU has (8 lanes with AVX-512): a length that is not a
// multiple of 8 exercises its remainder too, on zeros, infinities and subnormals as well.
TEST_F(SerialVectorOpsTest, InvOfAnOddLengthSameBits) {
  constexpr sunindextype kOdd = 2003;
  N_Vector x[2], z[2];
  for (int k = 0; k < 2; ++k) {
    x[k] = N_VNew_Serial(kOdd, ctx_);
    z[k] = N_VNew_Serial(kOdd, ctx_);
    owned_.push_back(x[k]);
    owned_.push_back(z[k]);
    if (k == 1) {
      UseCompiledSerialOps(x[k]);
      UseCompiledSerialOps(z[k]);
    }
    double* xd = N_VGetArrayPointer(x[k]);
    for (sunindextype i = 0; i < kOdd; ++i) xd[i] = data_[0][static_cast<std::size_t>(i % kN)];
    xd[0] = 0.0;
    xd[1] = -0.0;
    xd[2] = std::numeric_limits<double>::infinity();
    xd[3] = 4.9e-324;  // the smallest subnormal: its reciprocal overflows
    xd[kOdd - 1] = 3.0;
  }
  for (int k = 0; k < 2; ++k) N_VInv(x[k], z[k]);
  EXPECT_EQ(std::memcmp(N_VGetArrayPointer(z[0]), N_VGetArrayPointer(z[1]),
                        sizeof(double) * static_cast<std::size_t>(kOdd)),
            0);
}

TEST_F(SerialVectorOpsTest, ClonesInheritTheCompiledOps) {
  N_Vector x = Make(0, true);
  N_Vector clone = N_VClone(x);
  owned_.push_back(clone);
  EXPECT_EQ(clone->ops->nvlinearsum, x->ops->nvlinearsum);
  EXPECT_EQ(clone->ops->nvwrmsnorm, x->ops->nvwrmsnorm);
  N_Vector plain = Make(0, false);
  EXPECT_NE(clone->ops->nvlinearsum, plain->ops->nvlinearsum);
}

}  // namespace
}  // namespace sampleline::kernel
