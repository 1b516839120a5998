// Preconditioned conjugate gradient for a symmetric positive definite
// operator, matrix-free and indifferent to how the vectors are distributed:
// the caller passes the operator, the preconditioner and a global sum (an
// MPI_Allreduce in the LIGGGHTS fix, a no-op in the unit tests). Only the
// locally owned entries live in the vectors; the operator does its own ghost
// exchange. Pure C++, no LIGGGHTS and no MPI types.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace sinter {
namespace implicit {

struct PcgResult {
  int iterations = 0;          // operator applications after the start
  double residualNorm = 0.0;   // ||b - A x||_2 of the recurrence
  double rhsNorm = 0.0;        // ||b||_2
  double relativeResidual = 0.0;  // residualNorm / reference norm (0 if b == 0)
  bool converged = false;
  bool breakdown = false;      // p.Ap <= 0: operator not positive definite
};

// Solves A x = b from the start value in x.
//   applyA(p, q):   q = A p      (const std::vector<double>&, std::vector<double>&)
//   applyM(r, z):   z = M^-1 r   (the preconditioner; z = r for none)
//   globalSum(v, n): replaces v[0..n) by the sum over all ranks
// Converged when ||r|| <= tolerance * referenceNorm (the residual of the
// recurrence, not the preconditioned one); referenceNorm <= 0 means ||b||.
// b == 0 returns x = 0 at once. Every rank takes
// the same branches (all decisions use reduced quantities), so the ranks stay
// in step.
template <class ApplyA, class ApplyM, class GlobalSum>
PcgResult pcg(const std::vector<double>& b, std::vector<double>& x, ApplyA applyA,
              ApplyM applyM, GlobalSum globalSum, double tolerance, int maxIterations,
              double referenceNorm = 0.0) {
  const std::size_t n = b.size();
  PcgResult out;
  x.resize(n, 0.0);
  std::vector<double> r(n), z(n), p(n), q(n);

  // r = b - A x0 (skipped for a zero start value, the common case)
  double sums[3] = {0.0, 0.0, 0.0};
  bool zeroStart = true;
  for (std::size_t k = 0; k < n; ++k) zeroStart = zeroStart && x[k] == 0.0;
  sums[0] = zeroStart ? 0.0 : 1.0;
  globalSum(sums, 1);
  zeroStart = sums[0] == 0.0;
  if (zeroStart) {
    r = b;
  } else {
    applyA(x, q);
    for (std::size_t k = 0; k < n; ++k) r[k] = b[k] - q[k];
  }

  applyM(r, z);
  sums[0] = sums[1] = sums[2] = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sums[0] += b[k] * b[k];
    sums[1] += r[k] * r[k];
    sums[2] += r[k] * z[k];
  }
  globalSum(sums, 3);
  out.rhsNorm = std::sqrt(sums[0]);
  out.residualNorm = std::sqrt(sums[1]);
  double rz = sums[2];
  if (out.rhsNorm == 0.0) {
    for (std::size_t k = 0; k < n; ++k) x[k] = 0.0;
    out.residualNorm = 0.0;
    out.converged = true;
    return out;
  }
  const double reference = referenceNorm > 0.0 ? referenceNorm : out.rhsNorm;
  const double target = tolerance * reference;
  out.relativeResidual = out.residualNorm / reference;
  if (out.residualNorm <= target) {
    out.converged = true;
    return out;
  }

  p = z;
  for (int it = 1; it <= maxIterations; ++it) {
    applyA(p, q);
    sums[0] = 0.0;
    for (std::size_t k = 0; k < n; ++k) sums[0] += p[k] * q[k];
    globalSum(sums, 1);
    const double pq = sums[0];
    out.iterations = it;
    if (!(pq > 0.0) || !std::isfinite(pq)) {
      out.breakdown = true;
      return out;
    }
    const double alpha = rz / pq;
    for (std::size_t k = 0; k < n; ++k) {
      x[k] += alpha * p[k];
      r[k] -= alpha * q[k];
    }
    applyM(r, z);
    sums[0] = sums[1] = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      sums[0] += r[k] * r[k];
      sums[1] += r[k] * z[k];
    }
    globalSum(sums, 2);
    out.residualNorm = std::sqrt(sums[0]);
    out.relativeResidual = out.residualNorm / reference;
    if (out.residualNorm <= target) {
      out.converged = true;
      return out;
    }
    const double rzNew = sums[1];
    const double beta = rzNew / rz;
    rz = rzNew;
    for (std::size_t k = 0; k < n; ++k) p[k] = z[k] + beta * p[k];
  }
  return out;
}

}  // namespace implicit
}  // namespace sinter
