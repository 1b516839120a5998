// Preconditioner 3: an incomplete Cholesky factorisation of the part of
// A = M/dt + C that couples the spheres owned by this rank (Eigen's
// IncompleteCholesky, AMD ordering, limited fill). Couplings to ghost spheres
// are left out, so across ranks it is block Jacobi with one block per rank
// (non-overlapping additive Schwarz); within a rank it captures the contact
// network, which the per-sphere blocks of block Jacobi do not. Symmetric and
// positive definite, as PCG requires. Pure C++ (Eigen).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include "viscous_network.h"

namespace sinter {
namespace implicit {

class LocalCholesky {
 public:
  // Returns false if the factorisation failed (Eigen's info()).
  bool build(const ViscousNetwork& net, const std::vector<double>& diagonalBlocks) {
    const int nd = net.ndof();
    const int n = net.owned() * nd;
    n_ = n;
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<std::size_t>(n) * nd + net.contacts().size() * 2 * nd * nd);
    const std::size_t bs = static_cast<std::size_t>(nd) * nd;
    for (int k = 0; k < net.owned(); ++k)
      for (int a = 0; a < nd; ++a)
        for (int b = 0; b < nd; ++b) {
          const double v = diagonalBlocks[k * bs + a * nd + b];
          if (v != 0.0) t.emplace_back(k * nd + a, k * nd + b, v);
        }
    // off-diagonal block (i, j) of an owned pair: column b is the i-row
    // response to a unit velocity of j
    double zero[6] = {0, 0, 0, 0, 0, 0}, unit[6], col[6];
    for (const ViscousContact& c : net.contacts()) {
      if (!c.jOwned) continue;
      for (int b = 0; b < nd; ++b) {
        for (int a = 0; a < nd; ++a) unit[a] = a == b ? 1.0 : 0.0;
        for (int a = 0; a < nd; ++a) col[a] = 0.0;
        applyContact(c, nd, zero, unit, col, nullptr);
        for (int a = 0; a < nd; ++a) {
          if (col[a] == 0.0) continue;
          t.emplace_back(c.i * nd + a, c.j * nd + b, col[a]);
          t.emplace_back(c.j * nd + b, c.i * nd + a, col[a]);
        }
      }
    }
    Eigen::SparseMatrix<double> m(n, n);
    m.setFromTriplets(t.begin(), t.end());
    ic_.compute(m);
    nnz_ = m.nonZeros();
    return ic_.info() == Eigen::Success;
  }

  void apply(const std::vector<double>& r, std::vector<double>& z) const {
    z.resize(r.size());
    if (n_ == 0) return;
    Eigen::Map<const Eigen::VectorXd> rm(r.data(), n_);
    Eigen::Map<Eigen::VectorXd> zm(z.data(), n_);
    zm = ic_.solve(rm);
  }

  std::size_t bytes() const { return static_cast<std::size_t>(nnz_) * 2 * (sizeof(double) + sizeof(int)); }

 private:
  int n_ = 0;
  Eigen::Index nnz_ = 0;
  Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>> ic_;
};

}  // namespace implicit
}  // namespace sinter
