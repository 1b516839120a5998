#include "fix_insert_stream.h"  // must precede pair_gran.h users (incomplete public header)

#include "implicit_assembly.h"

#include <cmath>

#include "atom.h"
#include "neigh_list.h"
#include "pair_gran.h"

#include "sintering_contact.h"
#include "sintering_geometry.h"
#include "sintering_law.h"
#include "sintering_property_table.h"

using namespace LAMMPS_NS;

namespace LIGGGHTS {
namespace Sintering {

bool ImplicitAssembly::build(PairGran* pair, const SinteringPairLaw& law, int ndof, double dt,
                             bool impulse) {
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  double** x = atom->x;
  double** v = atom->v;
  double* radius = atom->radius;
  double* rmass = atom->rmass;
  int* type = atom->type;

  network_.reset(nlocal, nall, ndof);
  records_.clear();
  impulse_.clear();
  for (int i = 0; i < nlocal; ++i) {
    const double m = rmass[i];
    // the spin unknown is r omega (viscous_network.h): its moment is I / r^2
    network_.setInertia(i, m / dt, sinter::kSphereInertiaFactor * m / dt);
  }

  NeighList* list = pair->list;
  NeighList* hist = pair->listgranhistory;
  if (!list) return false;
  const int dnum = pair->dnum();
  const int inum = list->inum;
  int* ilist = list->ilist;
  int* numneigh = list->numneigh;
  int** firstneigh = list->firstneigh;
  double** firsthist = hist ? hist->firstdouble : nullptr;

  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    if (i >= nlocal) continue;
    const int* jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double* allHist = firsthist ? firsthist[i] : nullptr;
    for (int jj = 0; jj < jnum; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      sinter::ContactGeometry g;
      if (!sinter::contactGeometry(x[i], x[j], radius[i], radius[j], g)) continue;
      const double rStar = sinter::effectiveRadius(radius[i], radius[j]);
      const double stored =
          (allHist && law.neckOffset >= 0) ? allHist[dnum * jj + law.neckOffset] : 0.0;
      const double frozen =
          (allHist && law.frozenOffset >= 0) ? allHist[dnum * jj + law.frozenOffset] : 0.0;
      const sinter::PairLaw& pairLaw = law.table->law(type[i], type[j]);
      const double meff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
      const sinter::NormalContact c = sinter::evaluateNormal(pairLaw, rStar, g.overlap, 0.0,
                                                             stored, law.lawOptions, meff, frozen);
      // a spring (elastic neck beyond the end of sintering, or a cold
      // contact): F = -k (xi - xi_0), made implicit in the position as well
      // (dt k joins eta_n); 0 while sintering
      const double k = c.stiffness;
      sinter::implicit::ViscousContact vc = sinter::implicit::viscousContact(
          i, j, j < nlocal, g, c.normalViscosity + dt * k, c.tangentialViscosity, radius[i],
          radius[j]);
      // the springs and (without rotation) the turn of the normal force with
      // the line of centres are implicit in the position; the right-hand side
      // takes their share at v_k (viscous_network.h, StepSolver::prepareRhs).
      // With rotation the turn stays explicit: its linearised force is not
      // central, and the spins would take up its moment (angular momentum
      // not kept, tests/implicit/test_options.py)
      vc.springN = dt * k;
      double wk = 0.0;
      for (int a = 0; a < 3; ++a) wk += (v[i][a] - v[j][a]) * g.n[a];
      if (ndof == 3)
        vc.springT = sinter::implicit::geometricStiffness(c.forceAlongN - c.normalViscosity * wk,
                                                          radius[i] + radius[j] - g.overlap, dt);
      // the neck's resistance to rolling and twisting (viscous_network.h)
      if (ndof == 6)
        sinter::implicit::setNeckRotationResistance(vc, c.neckRadiusSq, radius[i], radius[j]);
      network_.addContact(vc);
      if (impulse) {
        // a sintering contact: its dashpot over the step is the impulse of
        // eta_n(xi) (neck_impulse.h, sintering_impulse.h); springs (capped or
        // cold contacts) stay linearly implicit
        sinter::implicit::ImpulseTerm t;
        t.active = !c.sinteringEnded && !c.cold && k == 0.0;
        t.dashpot = sinter::overlapDashpot(rStar, pairLaw.diffusionParameter,
                                           law.lawOptions.neckMemory ? c.storedNeckRadiusSq : 0.0,
                                           pairLaw.maxOverlapFactor);
        t.xi0 = g.overlap;
        t.eta0 = c.normalViscosity;
        t.wk = wk;
        for (int a = 0; a < 3; ++a) t.vt0[a] = v[i][a] - v[j][a] - wk * g.n[a];
        t.drivingForce = sinter::drivingForce(rStar, pairLaw.surfaceEnergy);
        // eta_t = eta pi a^2 (2 R*)^2 / (8 Delta) with a^2 = 4 R* x
        t.tangentialFactor =
            sinter::tangentialViscosity(pairLaw.viscosityRatio, 4.0 * rStar, rStar,
                                        pairLaw.diffusionParameter);
        t.etaT0 = c.tangentialViscosity;
        t.distance0 = radius[i] + radius[j] - g.overlap;
        impulse_.push_back(t);
      }
      records_.push_back(sinter::implicit::ContactRecord{radius[i] + radius[j], 2.0 * rStar,
                                                         g.overlap, c.normalViscosity, k});
    }
  }
  return true;
}

double ImplicitAssembly::bytes() const {
  return network_.contacts().capacity() * sizeof(sinter::implicit::ViscousContact) +
         records_.capacity() * sizeof(sinter::implicit::ContactRecord) +
         impulse_.capacity() * sizeof(sinter::implicit::ImpulseTerm);
}

}  // namespace Sintering
}  // namespace LIGGGHTS
