// The conjugate gradient of plugin/implicit/pcg.h on small dense systems:
// it must solve SPD systems to the tolerance, report the iteration count and
// the residual honestly, flag non-convergence and breakdown, and respect the
// start value and the reference norm.
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "pcg.h"
#include "preconditioner.h"

namespace {

using sinter::implicit::pcg;
using sinter::implicit::PcgResult;
using Vec = std::vector<double>;

Eigen::MatrixXd randomSpd(int n, double conditioning, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd q = Eigen::MatrixXd::NullaryExpr(n, n, [&]() { return u(gen); });
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(q);
  Eigen::MatrixXd Q = qr.householderQ();
  Eigen::VectorXd d(n);
  for (int k = 0; k < n; ++k) d[k] = std::pow(conditioning, double(k) / (n - 1));
  return Q * d.asDiagonal() * Q.transpose();
}

struct Dense {
  const Eigen::MatrixXd& a;
  void operator()(const Vec& p, Vec& q) const {
    Eigen::Map<const Eigen::VectorXd> pm(p.data(), p.size());
    Eigen::VectorXd r = a * pm;
    q.assign(r.data(), r.data() + r.size());
  }
};
auto identity = [](const Vec& r, Vec& z) { z = r; };
auto serialSum = [](double*, int) {};

Vec randomVec(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec b(n);
  for (double& x : b) x = u(gen);
  return b;
}

TEST(Pcg, SolvesSpdSystemToTolerance) {
  const int n = 40;
  Eigen::MatrixXd a = randomSpd(n, 1e3, 1);
  Vec b = randomVec(n, 2), x;
  PcgResult res = pcg(b, x, Dense{a}, identity, serialSum, 1e-12, 500);
  ASSERT_TRUE(res.converged);
  EXPECT_FALSE(res.breakdown);
  EXPECT_GT(res.iterations, 0);
  EXPECT_LE(res.relativeResidual, 1e-12);
  Eigen::VectorXd exact = a.llt().solve(Eigen::Map<Eigen::VectorXd>(b.data(), n));
  for (int k = 0; k < n; ++k) EXPECT_NEAR(x[k], exact[k], 1e-8 * exact.norm());
  // the reported residual is the true one (up to rounding of the recurrence)
  Vec ax;
  Dense{a}(x, ax);
  double r2 = 0, b2 = 0;
  for (int k = 0; k < n; ++k) {
    r2 += (b[k] - ax[k]) * (b[k] - ax[k]);
    b2 += b[k] * b[k];
  }
  EXPECT_LE(std::sqrt(r2 / b2), 1e-10);
}

TEST(Pcg, ReportsNonConvergence) {
  const int n = 60;
  Eigen::MatrixXd a = randomSpd(n, 1e6, 3);
  Vec b = randomVec(n, 4), x;
  PcgResult res = pcg(b, x, Dense{a}, identity, serialSum, 1e-14, 3);
  EXPECT_FALSE(res.converged);
  EXPECT_EQ(res.iterations, 3);
  EXPECT_GT(res.relativeResidual, 1e-14);
}

TEST(Pcg, FlagsBreakdownOnIndefiniteOperator) {
  const int n = 10;
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  a(3, 3) = -1.0;
  Vec b(n, 0.0), x;
  b[3] = 1.0;
  PcgResult res = pcg(b, x, Dense{a}, identity, serialSum, 1e-10, 50);
  EXPECT_TRUE(res.breakdown);
  EXPECT_FALSE(res.converged);
}

TEST(Pcg, ZeroRightHandSideGivesZero) {
  Eigen::MatrixXd a = randomSpd(8, 10.0, 5);
  Vec b(8, 0.0), x(8, 3.0);
  PcgResult res = pcg(b, x, Dense{a}, identity, serialSum, 1e-10, 50);
  EXPECT_TRUE(res.converged);
  EXPECT_EQ(res.iterations, 0);
  for (double v : x) EXPECT_EQ(v, 0.0);
}

TEST(Pcg, StartsFromTheGivenValue) {
  const int n = 30;
  Eigen::MatrixXd a = randomSpd(n, 1e2, 6);
  Vec b = randomVec(n, 7), x;
  pcg(b, x, Dense{a}, identity, serialSum, 1e-13, 500);
  Vec again = x;  // already the solution: no iteration needed
  PcgResult res = pcg(b, again, Dense{a}, identity, serialSum, 1e-8, 500);
  EXPECT_TRUE(res.converged);
  EXPECT_EQ(res.iterations, 0);
}

TEST(Pcg, ReferenceNormScalesTheTolerance) {
  const int n = 30;
  Eigen::MatrixXd a = randomSpd(n, 1e4, 8);
  Vec b = randomVec(n, 9), x1, x2;
  PcgResult tight = pcg(b, x1, Dense{a}, identity, serialSum, 1e-6, 500);
  // a reference 1e4 times ||b|| asks for 1e4 times less relative accuracy
  double bn = 0;
  for (double v : b) bn += v * v;
  PcgResult loose = pcg(b, x2, Dense{a}, identity, serialSum, 1e-6, 500, 1e4 * std::sqrt(bn));
  EXPECT_TRUE(tight.converged);
  EXPECT_TRUE(loose.converged);
  EXPECT_LT(loose.iterations, tight.iterations);
  EXPECT_NEAR(loose.relativeResidual * 1e4 * std::sqrt(bn), loose.residualNorm,
              1e-12 * loose.residualNorm + 1e-300);
}

TEST(Pcg, JacobiHelpsABadlyScaledSystem) {
  // a well conditioned matrix, badly scaled by a diagonal
  const int n = 50;
  Eigen::MatrixXd core = randomSpd(n, 10.0, 10);
  Eigen::VectorXd s(n);
  for (int k = 0; k < n; ++k) s[k] = std::pow(1e3, double(k % 7) / 6.0);
  Eigen::MatrixXd a = s.asDiagonal() * core * s.asDiagonal();
  Vec blocks(n);  // 1x1 "blocks"
  for (int k = 0; k < n; ++k) blocks[k] = a(k, k);
  sinter::implicit::Preconditioner jacobi;
  ASSERT_TRUE(jacobi.build(sinter::implicit::PreconditionerKind::kJacobi, 1, blocks));
  Vec b = randomVec(n, 11), x1, x2;
  PcgResult plain = pcg(b, x1, Dense{a}, identity, serialSum, 1e-10, 2000);
  PcgResult pre = pcg(b, x2, Dense{a},
                      [&](const Vec& r, Vec& z) { jacobi.apply(r, z); }, serialSum, 1e-10, 2000);
  ASSERT_TRUE(plain.converged);
  ASSERT_TRUE(pre.converged);
  EXPECT_LT(pre.iterations, plain.iterations);
}

TEST(Preconditioner, BlockJacobiInvertsTheBlocks) {
  // two 3x3 SPD blocks: applying the preconditioner to B_k e gives e
  Eigen::MatrixXd b1 = randomSpd(3, 50.0, 12), b2 = randomSpd(3, 5.0, 13);
  Vec blocks;
  for (const Eigen::MatrixXd* b : {&b1, &b2})
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) blocks.push_back((*b)(i, j));
  sinter::implicit::Preconditioner bj;
  ASSERT_TRUE(bj.build(sinter::implicit::PreconditionerKind::kBlockJacobi, 3, blocks));
  Eigen::VectorXd e(6);
  e << 1, -2, 3, 0.5, 0.25, -1;
  Eigen::VectorXd be(6);
  be.head<3>() = b1 * e.head<3>();
  be.tail<3>() = b2 * e.tail<3>();
  Vec r(be.data(), be.data() + 6), z;
  bj.apply(r, z);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(z[k], e[k], 1e-12);
}

TEST(Preconditioner, RejectsANonPositiveBlock) {
  Vec blocks = {1, 0, 0, 0, -1, 0, 0, 0, 1};
  sinter::implicit::Preconditioner bj;
  EXPECT_FALSE(bj.build(sinter::implicit::PreconditionerKind::kBlockJacobi, 3, blocks));
  sinter::implicit::Preconditioner j;
  EXPECT_FALSE(j.build(sinter::implicit::PreconditionerKind::kJacobi, 3, blocks));
}

}  // namespace
