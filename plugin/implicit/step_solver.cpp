#include "step_solver.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "atom.h"
#include "comm.h"

using namespace LAMMPS_NS;
using sinter::implicit::PreconditionerKind;

namespace LIGGGHTS {
namespace Sintering {

void StepSolver::globalSum(double* values, int n) {
  double local[8];
  for (int k = 0; k < n; ++k) local[k] = values[k];
  MPI_Allreduce(local, values, n, MPI_DOUBLE, MPI_SUM, world);
}

void StepSolver::applyOperator(const sinter::implicit::ViscousNetwork& network,
                               GhostExchange& ghosts, const std::vector<double>& p,
                               std::vector<double>& q) {
  const int nd = network.ndof();
  const std::size_t nOwned = static_cast<std::size_t>(network.owned()) * nd;
  std::copy(p.begin(), p.begin() + nOwned, extended_.begin());
  ghosts.forward(extended_.data(), nd);
  q.resize(nOwned);
  network.apply(extended_.data(), q.data());
}

void StepSolver::prepareRhs(const sinter::implicit::ViscousNetwork& network,
                            GhostExchange& ghosts, sinter::implicit::ImplicitCounters& counters) {
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int nd = network.ndof();
  double** v = atom->v;
  double** f = atom->f;
  double** omega = atom->omega;
  double** torque = atom->torque;
  double* radius = atom->radius;
  // right-hand side: the forces (and torques) that the pair style and the
  // other fixes computed at (x_k, v_k); the unknown is the velocity change
  rhs_.assign(static_cast<std::size_t>(nlocal) * nd, 0.0);
  for (int i = 0; i < nlocal; ++i) {
    for (int a = 0; a < 3; ++a) rhs_[i * nd + a] = f[i][a];
    // the spin unknown is r omega (viscous_network.h): its row is torque / r
    if (nd == 6)
      for (int a = 0; a < 3; ++a) rhs_[i * nd + 3 + a] = torque[i][a] / radius[i];
  }
  extended_.assign(static_cast<std::size_t>(nall) * nd, 0.0);

  // The tolerance is relative to the right-hand side of the velocity form
  // (M/dt + C) v_{k+1} = M v_k/dt + F_s, i.e. to ||A v_k + f||: a relative
  // accuracy of the new velocities, not of their (small) change.
  solution_.assign(rhs_.size(), 0.0);
  for (int i = 0; i < nlocal; ++i) {
    for (int a = 0; a < 3; ++a) solution_[i * nd + a] = v[i][a];
    if (nd == 6)
      for (int a = 0; a < 3; ++a) solution_[i * nd + 3 + a] = radius[i] * omega[i][a];
  }
  std::vector<double> av;
  applyOperator(network, ghosts, solution_, av);
  // the springs' term of the linearisation about v_k (viscous_network.h),
  // with the ghosts' velocities as the pair style saw them (periodic images
  // in a deforming box carry its velocity)
  std::vector<double> vk(static_cast<std::size_t>(nall) * nd, 0.0);
  for (int i = 0; i < nall; ++i)
    for (int a = 0; a < 3; ++a) vk[static_cast<std::size_t>(i) * nd + a] = v[i][a];
  network.subtractSpringTerms(vk.data(), rhs_.data());
  double ref = 0.0;
  for (std::size_t k = 0; k < av.size(); ++k) ref += (av[k] + rhs_[k]) * (av[k] + rhs_[k]);
  globalSum(&ref, 1);
  ref = std::sqrt(ref);
  reference_ = ref;
  counters.operatorApplications += 1.0;
}

sinter::implicit::PcgResult StepSolver::solve(const sinter::implicit::ViscousNetwork& network,
                                              GhostExchange& ghosts,
                                              const sinter::implicit::ImplicitOptions& options,
                                              sinter::implicit::ImplicitCounters& counters,
                                              bool& blockOk) {
  blockOk = buildPreconditioner(network, options);
  if (!blockOk) return sinter::implicit::PcgResult();
  prepareRhs(network, ghosts, counters);
  solution_.assign(rhs_.size(), 0.0);
  const sinter::implicit::PcgResult res =
      runPcg(network, ghosts, rhs_, solution_, options.tolerance,
             static_cast<int>(options.maxIterations), reference_, counters);
  counters.totalSolves += 1.0;
  return res;
}

// The preconditioned conjugate gradient on A x = b from x, to
// ||b - A x|| <= tolerance * reference, with the preconditioner built last.
sinter::implicit::PcgResult StepSolver::runPcg(
    const sinter::implicit::ViscousNetwork& network, GhostExchange& ghosts,
    const std::vector<double>& b, std::vector<double>& x, double tolerance, int maxIterations,
    double reference, sinter::implicit::ImplicitCounters& counters) {
  const sinter::implicit::PcgResult res = sinter::implicit::pcg(
      b, x,
      [&](const std::vector<double>& p, std::vector<double>& q) {
        applyOperator(network, ghosts, p, q);
      },
      [this](const std::vector<double>& r, std::vector<double>& z) {
        if (useCholesky_)
          cholesky_.apply(r, z);
        else
          preconditioner_.apply(r, z);
      },
      [this](double* values, int n) { globalSum(values, n); }, tolerance, maxIterations,
      reference);
  counters.operatorApplications += res.iterations;
  counters.totalIterations += res.iterations;
  return res;
}

bool StepSolver::buildPreconditioner(const sinter::implicit::ViscousNetwork& network,
                                     const sinter::implicit::ImplicitOptions& options) {
  const int nd = network.ndof();
  const PreconditionerKind kind =
      static_cast<PreconditionerKind>(static_cast<int>(options.preconditioner));
  network.diagonalBlocks(blocks_);
  useCholesky_ = false;
  choleskyFailed_ = false;
  if (kind == PreconditionerKind::kLocalCholesky) {
    useCholesky_ = cholesky_.build(network, blocks_);
    choleskyFailed_ = !useCholesky_;
  }
  const PreconditionerKind fallback =
      kind == PreconditionerKind::kLocalCholesky ? PreconditionerKind::kBlockJacobi : kind;
  return useCholesky_ || preconditioner_.build(fallback, nd, blocks_);
}

sinter::implicit::PcgResult StepSolver::solveSystem(
    const sinter::implicit::ViscousNetwork& network, GhostExchange& ghosts,
    const std::vector<double>& b, std::vector<double>& x, double target, int maxIterations,
    sinter::implicit::ImplicitCounters& counters) {
  // pcg stops at ||r|| <= tolerance * reference: reference 1, tolerance the target
  return runPcg(network, ghosts, b, x, target, maxIterations, 1.0, counters);
}

const std::vector<double>& StepSolver::withGhosts(const std::vector<double>& p,
                                                  GhostExchange& ghosts, int ndof) {
  const std::size_t n = static_cast<std::size_t>(atom->nlocal + atom->nghost) * ndof;
  if (extended_.size() < n) extended_.resize(n, 0.0);
  std::copy(p.begin(), p.end(), extended_.begin());
  ghosts.forward(extended_.data(), ndof);
  return extended_;
}

const std::vector<double>& StepSolver::solutionWithGhosts(GhostExchange& ghosts, int ndof) {
  std::copy(solution_.begin(), solution_.end(), extended_.begin());
  ghosts.forward(extended_.data(), ndof);
  return extended_;
}

double StepSolver::bytes() const {
  return (blocks_.capacity() + rhs_.capacity() + solution_.capacity() + extended_.capacity()) *
             sizeof(double) +
         preconditioner_.bytes() + cholesky_.bytes();
}

}  // namespace Sintering
}  // namespace LIGGGHTS
