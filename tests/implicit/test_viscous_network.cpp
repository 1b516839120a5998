// The contact operator of plugin/implicit/viscous_network.h against the law
// core: for every contact, -A_c u must be exactly the dashpot forces and
// torques of sinter::pairForces (surface energy 0, so only the viscous part
// is left), with and without rotation. A must be symmetric, positive
// semi-definite, blind to rigid motion, and the same whether the spheres
// live on one rank or on two (owned rows plus ghost copies).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "sintering_pair_forces.h"
#include "viscous_network.h"

namespace {

using Eigen::Vector3d;
using sinter::implicit::ViscousContact;
using sinter::implicit::ViscousNetwork;

sinter::PairLaw viscousOnlyLaw() {
  sinter::PairLaw law;
  law.surfaceEnergy = 0.0;  // no driving force: pairForces is the dashpot alone
  law.diffusionParameter = 1e-30;
  law.viscosityRatio = 0.01;
  return law;
}

Vector3d randomVector(std::mt19937& gen, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return scale * Vector3d(u(gen), u(gen), u(gen));
}

// The contact of two spheres as the LIGGGHTS fix builds it (ImplicitAssembly;
// neckRotation: with the neck's rolling and twisting resistance, as the fix
// does with rotation).
ViscousContact contactOf(const sinter::Sphere& si, const sinter::Sphere& sj,
                         const sinter::PairLaw& law, int i, int j, bool neckRotation = false) {
  // some pairs of the network fixture below are apart: no contact test here
  const sinter::ContactGeometry g =
      sinter::pairGeometry(si.x.data(), sj.x.data(), si.radius, sj.radius);
  const double rStar = sinter::effectiveRadius(si.radius, sj.radius);
  const sinter::NormalContact c =
      sinter::evaluateNormal(law, rStar, g.overlap, 0.0, 0.0, sinter::LawOptions{});
  ViscousContact vc = sinter::implicit::viscousContact(i, j, true, g, c.normalViscosity,
                                                       c.tangentialViscosity, si.radius, sj.radius);
  if (neckRotation)
    sinter::implicit::setNeckRotationResistance(vc, c.neckRadiusSq, si.radius, sj.radius);
  return vc;
}

class ContactMatchesLaw : public ::testing::TestWithParam<bool> {};

TEST_P(ContactMatchesLaw, ForcesAndTorquesOfTheDashpots) {
  const bool rotation = GetParam();
  const int nd = rotation ? 6 : 3;
  std::mt19937 gen(42);
  const sinter::PairLaw law = viscousOnlyLaw();
  for (int trial = 0; trial < 20; ++trial) {
    sinter::Sphere si, sj;
    si.radius = 1e-6;
    sj.radius = 0.8e-6;
    Vector3d n = randomVector(gen, 1.0).normalized();
    const double overlap = 0.02e-6 * (1 + trial);
    si.x = randomVector(gen, 1e-6);
    sj.x = si.x + (si.radius + sj.radius - overlap) * n;
    si.v = randomVector(gen, 1e-3);
    sj.v = randomVector(gen, 1e-3);
    si.omega = randomVector(gen, 1e3);
    sj.omega = randomVector(gen, 1e3);
    const sinter::PairForces pf =
        sinter::pairForces(si, sj, law, 0.0, sinter::LawOptions{}, rotation);
    ASSERT_TRUE(pf.inContact);

    const ViscousContact vc = contactOf(si, sj, law, 0, 1);
    std::vector<double> u(2 * nd, 0.0), yi(nd, 0.0), yj(nd, 0.0);
    for (int k = 0; k < 3; ++k) {
      u[k] = si.v[k];
      u[nd + k] = sj.v[k];
      if (rotation) {  // the spin unknowns are r omega, their rows torque / r
        u[3 + k] = si.radius * si.omega[k];
        u[nd + 3 + k] = sj.radius * sj.omega[k];
      }
    }
    sinter::implicit::applyContact(vc, nd, &u[0], &u[nd], yi.data(), yj.data());
    const double fScale = pf.forceOnI.norm();
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(-yi[k], pf.forceOnI[k], 1e-12 * fScale);
      EXPECT_NEAR(-yj[k], -pf.forceOnI[k], 1e-12 * fScale);
    }
    if (rotation) {
      const double tScale = pf.torqueOnI.norm() + pf.torqueOnJ.norm();
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(-yi[3 + k] * si.radius, pf.torqueOnI[k], 1e-12 * tScale);
        EXPECT_NEAR(-yj[3 + k] * sj.radius, pf.torqueOnJ[k], 1e-12 * tScale);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RotationOffOn, ContactMatchesLaw, ::testing::Values(false, true));

// A little network: five spheres, six contacts, random geometry.
struct Fixture {
  std::vector<sinter::Sphere> s;
  std::vector<std::pair<int, int>> pairs = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 2}, {1, 3}};
  explicit Fixture(unsigned seed) {
    std::mt19937 gen(seed);
    s.resize(5);
    s[0].radius = 1e-6;
    s[0].x = Vector3d::Zero();
    for (int k = 1; k < 5; ++k) {
      s[k].radius = 1e-6 * (0.8 + 0.05 * k);
      // place near the previous one, touching
      const Vector3d n = randomVector(gen, 1.0).normalized();
      s[k].x = s[k - 1].x + (s[k - 1].radius + s[k].radius - 0.03e-6) * n;
    }
  }
  ViscousNetwork network(int nd, double massOverDt, bool neckRotation = false) const {
    ViscousNetwork net;
    net.reset(5, 5, nd);
    for (int k = 0; k < 5; ++k) net.setInertia(k, massOverDt * (1 + k), 0.1 * massOverDt);
    for (auto& p : pairs)
      net.addContact(contactOf(s[p.first], s[p.second], viscousOnlyLaw(), p.first, p.second,
                               neckRotation));
    return net;
  }
};

Eigen::MatrixXd dense(const ViscousNetwork& net) {
  const int n = net.owned() * net.ndof();
  Eigen::MatrixXd a(n, n);
  std::vector<double> e(n), y(n);
  for (int c = 0; c < n; ++c) {
    for (int k = 0; k < n; ++k) e[k] = k == c ? 1.0 : 0.0;
    net.apply(e.data(), y.data());
    for (int r = 0; r < n; ++r) a(r, c) = y[r];
  }
  return a;
}

TEST(ViscousNetwork, SymmetricPositiveSemiDefiniteWithRigidNullSpace) {
  for (int variant = 0; variant < 3; ++variant) {
    const int nd = variant == 0 ? 3 : 6;
    Fixture fx(7);
    const ViscousNetwork net = fx.network(nd, 0.0, variant == 2);
    const Eigen::MatrixXd a = dense(net);
    EXPECT_LE((a - a.transpose()).norm(), 1e-12 * a.norm()) << "ndof " << nd;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a);
    EXPECT_GE(es.eigenvalues().minCoeff(), -1e-10 * es.eigenvalues().maxCoeff());
    // rigid translation
    Eigen::VectorXd t = Eigen::VectorXd::Zero(5 * nd);
    for (int k = 0; k < 5; ++k) t.segment<3>(k * nd) = Vector3d(0.3, -1.0, 2.0);
    EXPECT_LE((a * t).norm(), 1e-12 * a.norm() * t.norm());
    if (nd == 6) {
      // rigid rotation: v_k = w x x_k, omega_k = w (spin unknown r_k w)
      const Vector3d w(0.5, 1.0, -0.7);
      Eigen::VectorXd r(5 * nd);
      for (int k = 0; k < 5; ++k) {
        r.segment<3>(k * nd) = w.cross(fx.s[k].x);
        r.segment<3>(k * nd + 3) = fx.s[k].radius * w;
      }
      EXPECT_LE((a * r).norm(), 1e-9 * a.norm() * r.norm());
    }
  }
}

TEST(ViscousNetwork, InertiaOnTheDiagonalAndBlocksMatchTheOperator) {
  for (int variant = 0; variant < 3; ++variant) {
    const int nd = variant == 0 ? 3 : 6;
    Fixture fx(8);
    const ViscousNetwork net = fx.network(nd, 2.5, variant == 2);
    const Eigen::MatrixXd a = dense(net);
    const Eigen::MatrixXd c = dense(fx.network(nd, 0.0, variant == 2));
    for (int k = 0; k < 5; ++k)
      for (int q = 0; q < nd; ++q) {
        const double m = q < 3 ? 2.5 * (1 + k) : 0.25;
        EXPECT_NEAR(a(k * nd + q, k * nd + q) - c(k * nd + q, k * nd + q), m, 1e-12 * a.norm());
      }
    std::vector<double> blocks;
    net.diagonalBlocks(blocks);
    ASSERT_EQ(blocks.size(), static_cast<std::size_t>(5 * nd * nd));
    for (int k = 0; k < 5; ++k)
      for (int p = 0; p < nd; ++p)
        for (int q = 0; q < nd; ++q)
          EXPECT_NEAR(blocks[k * nd * nd + p * nd + q], a(k * nd + p, k * nd + q), 1e-12 * a.norm());
  }
}

// The same product with the spheres split over two "ranks": each owns its
// rows and holds ghost copies of the other's spheres; a contact across the
// split is listed on both ranks, each adding only its own row (newton off).
TEST(ViscousNetwork, TwoRanksWithGhostsGiveTheSameProduct) {
  for (int variant = 0; variant < 3; ++variant) {
    const int nd = variant == 0 ? 3 : 6;
    const bool neck = variant == 2;
    Fixture fx(9);
    const ViscousNetwork whole = fx.network(nd, 1.0, neck);
    std::mt19937 gen(3);
    std::vector<double> p(5 * nd), yWhole(5 * nd);
    for (double& x : p) x = std::uniform_real_distribution<double>(-1, 1)(gen);
    whole.apply(p.data(), yWhole.data());

    const std::vector<int> rankOf = {0, 0, 1, 1, 0};
    std::vector<double> yCombined(5 * nd, 0.0);
    for (int rank = 0; rank < 2; ++rank) {
      // local numbering: owned first, then ghosts
      std::vector<int> local(5, -1), global;
      for (int k = 0; k < 5; ++k)
        if (rankOf[k] == rank) {
          local[k] = static_cast<int>(global.size());
          global.push_back(k);
        }
      const int nOwned = static_cast<int>(global.size());
      for (int k = 0; k < 5; ++k)
        if (rankOf[k] != rank) {
          local[k] = static_cast<int>(global.size());
          global.push_back(k);
        }
      ViscousNetwork net;
      net.reset(nOwned, 5, nd);
      for (int l = 0; l < nOwned; ++l) net.setInertia(l, 1.0 * (1 + global[l]), 0.1);
      for (auto& pr : fx.pairs) {
        for (int side = 0; side < 2; ++side) {
          const int gi = side == 0 ? pr.first : pr.second;
          const int gj = side == 0 ? pr.second : pr.first;
          if (rankOf[gi] != rank) continue;
          // both owned: listed once (from the lower index); else from the owned side
          if (rankOf[gj] == rank && side == 1) continue;
          ViscousContact c =
              contactOf(fx.s[gi], fx.s[gj], viscousOnlyLaw(), local[gi], local[gj], neck);
          c.jOwned = rankOf[gj] == rank;
          net.addContact(c);
        }
      }
      std::vector<double> pl(5 * nd), yl(nOwned * nd);
      for (int l = 0; l < 5; ++l)
        for (int q = 0; q < nd; ++q) pl[l * nd + q] = p[global[l] * nd + q];
      net.apply(pl.data(), yl.data());
      for (int l = 0; l < nOwned; ++l)
        for (int q = 0; q < nd; ++q) yCombined[global[l] * nd + q] = yl[l * nd + q];
    }
    double scale = 0;
    for (double y : yWhole) scale = std::max(scale, std::fabs(y));
    for (int k = 0; k < 5 * nd; ++k) EXPECT_NEAR(yCombined[k], yWhole[k], 1e-13 * scale);
  }
}

// The neck's rolling and twisting resistance (setNeckRotationResistance):
// the moments eta_n a^2 / 12 and eta_t a^2 / 2 per unit relative angular
// velocity, opposite on the two spheres, none for a common spin; with it a
// pair of spheres in contact keeps only its six rigid motions as zero
// modes, without it also the three relative rotations (rolling, twisting),
// held by nothing but the spin inertia.
TEST(NeckRotation, MomentsAndZeroModesOfOnePair) {
  std::mt19937 gen(5);
  const sinter::PairLaw law = viscousOnlyLaw();
  sinter::Sphere si, sj;
  si.radius = 1e-6;
  sj.radius = 0.8e-6;
  const Vector3d n = randomVector(gen, 1.0).normalized();
  si.x = Vector3d::Zero();
  sj.x = (si.radius + sj.radius - 0.05e-6) * n;
  const ViscousContact c = contactOf(si, sj, law, 0, 1, true);
  const sinter::ContactGeometry g =
      sinter::pairGeometry(si.x.data(), sj.x.data(), si.radius, sj.radius);
  const sinter::NormalContact nc = sinter::evaluateNormal(
      law, sinter::effectiveRadius(si.radius, sj.radius), g.overlap, 0.0, 0.0, sinter::LawOptions{});
  EXPECT_DOUBLE_EQ(c.kRoll, nc.normalViscosity * nc.neckRadiusSq / 12.0);
  EXPECT_DOUBLE_EQ(c.kTwist, nc.tangentialViscosity * nc.neckRadiusSq / 2.0);
  ASSERT_GT(c.kRoll, 0.0);

  // sphere i twists about n and rolls about an axis t in the contact plane
  // at 1 rad/s against sphere j at rest: moments -kTwist n, -kRoll t on i
  const Vector3d t = n.cross(randomVector(gen, 1.0)).normalized();
  for (int mode = 0; mode < 2; ++mode) {
    const Vector3d axis = mode == 0 ? n : t;
    const double k = mode == 0 ? c.kTwist : c.kRoll;
    double si6[3], sj6[3] = {0, 0, 0}, yi[3] = {0, 0, 0}, yj[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) si6[a] = si.radius * axis[a];  // spin unknown r omega
    sinter::implicit::applyNeckRotation(c, si6, sj6, yi, yj);
    for (int a = 0; a < 3; ++a) {  // rows are minus moment / r
      EXPECT_NEAR(-yi[a] * si.radius, -k * axis[a], 1e-12 * k);
      EXPECT_NEAR(-yj[a] * sj.radius, k * axis[a], 1e-12 * k);
    }
  }

  for (int withNeck = 0; withNeck < 2; ++withNeck) {
    ViscousNetwork net;
    net.reset(2, 2, 6);
    ViscousContact cc = c;
    if (!withNeck) cc.kRoll = cc.kTwist = 0.0;
    net.addContact(cc);
    const Eigen::MatrixXd a = dense(net);
    EXPECT_LE((a - a.transpose()).norm(), 1e-12 * a.norm());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a);
    int zero = 0;
    for (int k = 0; k < 12; ++k)
      if (std::fabs(es.eigenvalues()[k]) <= 1e-9 * es.eigenvalues().maxCoeff()) ++zero;
    EXPECT_EQ(zero, withNeck ? 6 : 9) << (withNeck ? "with" : "without") << " the neck term";
  }
}

// The springs' share of the operator (springN n n^T on the relative
// translation along n, springT across it) is what subtractSpringTerms takes
// off the right-hand side at v_k: A p - A_0 p = S p, with A_0 the same
// network without the springs (etaN without dt k, no springT).
TEST(SpringTerms, TheSpringShareOfTheOperator) {
  for (int nd : {3, 6}) {
    Fixture fx(11);
    const ViscousNetwork base = fx.network(nd, 0.5);
    ViscousNetwork full;
    full.reset(5, 5, nd);
    for (int k = 0; k < 5; ++k) full.setInertia(k, 0.5 * (1 + k), 0.05);
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (ViscousContact c : base.contacts()) {
      c.springN = 3.0 * u(gen) * c.etaN;
      c.etaN += c.springN;
      c.springT = 2.0 * u(gen) * c.etaT;
      full.addContact(c);
    }
    std::vector<double> p(5 * nd), ya(5 * nd), yb(5 * nd), s(5 * nd, 0.0);
    for (double& x : p) x = std::uniform_real_distribution<double>(-1, 1)(gen);
    full.apply(p.data(), ya.data());
    base.apply(p.data(), yb.data());
    full.subtractSpringTerms(p.data(), s.data());
    double scale = 0.0;
    for (double y : ya) scale = std::max(scale, std::fabs(y));
    for (int k = 0; k < 5 * nd; ++k)
      EXPECT_NEAR(ya[k] - yb[k], -s[k], 1e-13 * scale) << "ndof " << nd << " row " << k;
    // the spring share is a relative-translation term: blind to a rigid translation
    std::vector<double> t(5 * nd, 0.0), st(5 * nd, 0.0);
    for (int k = 0; k < 5; ++k)
      for (int a = 0; a < 3; ++a) t[k * nd + a] = 1.0 + a;
    full.subtractSpringTerms(t.data(), st.data());
    for (double x : st) EXPECT_NEAR(x, 0.0, 1e-13 * scale);
  }
}

// geometricStiffness is the derivative of a central attractive force F
// (on i, towards j) with respect to the position of j across the line of
// centres: moving j by u (u.n = 0) turns the force by (F/d) u, which the
// operator's term springT / dt u reproduces; a repulsive force gives none.
TEST(SpringTerms, GeometricStiffnessIsTheTurnOfTheForce) {
  const Vector3d xi(0.1e-6, -0.2e-6, 0.3e-6), xj(1.9e-6, 0.4e-6, -0.1e-6);
  const double d = (xj - xi).norm(), force = 2.3e-6, dt = 0.7;
  const Vector3d n = (xj - xi) / d;
  const Vector3d u = 1e-6 * d * n.cross(Vector3d(0.3, 1.0, -0.2)).normalized();
  auto forceOnI = [&](const Vector3d& xjMoved) {
    return Vector3d(force * (xjMoved - xi).normalized());
  };
  const Vector3d change = forceOnI(xj + u) - forceOnI(xj - u);  // central difference, 2u
  const double springT = sinter::implicit::geometricStiffness(force, d, dt);
  EXPECT_NEAR(springT, dt * force / d, 1e-15 * dt * force / d);
  // the operator's force on i for v_j = u/dt (v_i = 0): -springT (v_i - v_j)_across = springT u/dt
  const Vector3d operatorForce = springT / dt * (2.0 * u);
  EXPECT_LE((change - operatorForce).norm(), 1e-9 * operatorForce.norm());
  EXPECT_EQ(sinter::implicit::geometricStiffness(-force, d, dt), 0.0);
  EXPECT_EQ(sinter::implicit::geometricStiffness(force, 0.0, dt), 0.0);
}

}  // namespace
