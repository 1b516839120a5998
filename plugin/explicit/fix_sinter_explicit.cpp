#include "fix_insert_stream.h"  // must precede pair_gran.h users (incomplete public header)

#include "fix_sinter_explicit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "pair_gran.h"
#include "update.h"

#include "explicit_mechanics.h"
#include "mass_scaling.h"
#include "sintering_contact.h"
#include "sintering_error.h"
#include "sintering_geometry.h"
#include "sintering_law.h"
#include "sintering_property_table.h"

using namespace LAMMPS_NS;
using namespace FixConst;
using sinter::explicit_scheme::ExplicitOptions;

namespace LIGGGHTS {
namespace Sintering {

const char* const FixSinterExplicit::kId = "explicit";
const char* const FixSinterExplicit::kStyle = "sinter/explicit";

namespace {
const char* const kCaller = "pair gran model sintering explicitScheme";
// the computes the fix samples the virial pressure with (contact forces
// only: the kinetic part is an artefact of the mass scaling)
const char* const kTempId = "explicit_temp";
const char* const kPressureId = "explicit_pressure";

// The global restart state (doubles): kStateMagic (layout version), the
// segment length, the kScalarCount scalars of stateScalars() in that order,
// the largest atom tag M, then S_i of the atoms with tags 1..M (0: no atom).
constexpr double kStateMagic = 1.0;
constexpr int kScalarCount = 23;
constexpr int kStateHeader = 2 + kScalarCount + 1;
}  // namespace

FixSinterExplicit::FixSinterExplicit(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  time_integrate = 1;
  vector_flag = 1;
  size_vector = kVectorSize;
  global_freq = 1;
  extvector = 0;
  nevery = 1;
  box_change_size = 1;
  create_attribute = 1;
  dynamic_group_allow = 0;
  comm_forward = 2;
  restart_global = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  for (int i = 0; i < atom->nlocal; ++i) scaling_[i] = 1.0;
  addComputes();
}

FixSinterExplicit::~FixSinterExplicit() {
  atom->delete_callback(id, 0);
  memory->destroy(scaling_);
}

int FixSinterExplicit::setmask() { return INITIAL_INTEGRATE | FINAL_INTEGRATE | END_OF_STEP; }

void FixSinterExplicit::fail(const std::string& what) {
  failAll(lmp, std::string(kCaller) + ": " + what);
}

void FixSinterExplicit::configure(const ExplicitOptions& options) {
  if (started_ && options.segment() != options_.segment() && stepInSegment_ != 0)
    fail("explicitSegmentSteps cannot change inside a segment");
  options_ = options;
  box_ = started_ ? box_ : sinter::explicit_scheme::BoxController(options_.boxGain,
                                                                  options_.rateExponent);
}

void FixSinterExplicit::attach(const SinteringPairLaw& law) {
  law_ = law;
  attached_ = true;
}

void FixSinterExplicit::init() {
  if (!attached_ || !law_.table)
    fail("fix explicit was created by 'pair_style gran model sintering ... explicitScheme on', "
         "but the current pair style is not that one; 'unfix explicit' or restore the pair style");
  attached_ = false;
  pair_ = dynamic_cast<PairGran*>(force->pair_match("gran", 0));
  if (!pair_) fail("needs pair_style gran model sintering");
  if (force->newton_pair) fail("needs newton off (pair gran with contact history requires it)");
  if (domain->dimension != 3) fail("works in 3d only");
  if (!atom->sphere_flag || !atom->rmass || !atom->radius || !atom->omega || !atom->density)
    fail("needs atom_style granular (per-atom radius, mass, density and omega)");
  if (!comm->ghost_velocity) fail("needs 'communicate single vel yes'");
  if (force->ftm2v != 1.0) fail("needs units si (ftm2v = 1)");
  if (igroup != group->find("all")) fail("integrates group all");
  if (!domain->xperiodic || !domain->yperiodic || !domain->zperiodic || domain->triclinic)
    fail("controls a periodic orthogonal box: needs 'boundary p p p'");
  for (int i = 0; i < modify->nfix; ++i) {
    Fix* f = modify->fix[i];
    if (f == this) continue;
    if (f->time_integrate) {
      std::ostringstream s;
      s << "fix " << f->id << " (" << f->style << ") also integrates the motion; with "
        << "'explicitScheme on' the sintering fix 'explicit' replaces it: 'unfix " << f->id
        << "', or set 'explicitScheme off'";
      fail(s.str());
    }
    if (f->box_change_size || f->box_change_shape) {
      std::ostringstream s;
      s << "fix " << f->id << " (" << f->style << ") changes the box, which the fix 'explicit' "
        << "controls for zero mean stress: 'unfix " << f->id << "'";
      fail(s.str());
    }
  }
  pressure_ = modify->compute[addComputes()];
  // the box velocity, for the periodic images and the atoms that cross the
  // boundary (as fix deform ... remap v; Domain::init has reset these)
  domain->deform_flag = 1;
  domain->deform_vremap = 1;
  domain->deform_groupbit = groupbit;
  // AtomVec copied these flags from the domain in atom->init(), which runs
  // before modify->init(): copy them again (AtomVec::init does only that)
  atom->avec->init();
}

// The pressure of the contact forces, sampled over each segment's second
// half; returns its index. Created with the fix (and again at init if
// deleted): LIGGGHTS lists the computes that need the virial when the
// integrator is initialised, before the fixes are, so a compute created in
// the fix's init() would only be tallied from the next run on (the first
// run after read_restart would stop with "Virial was not tallied").
int FixSinterExplicit::addComputes() {
  if (modify->find_compute(kTempId) < 0) {
    char a0[32], a1[] = "all", a2[] = "temp";
    std::strcpy(a0, kTempId);
    char* args[3] = {a0, a1, a2};
    modify->add_compute(3, args);
  }
  int ip = modify->find_compute(kPressureId);
  if (ip < 0) {
    char a0[32], a1[] = "all", a2[] = "pressure", a3[32], a4[] = "virial";
    std::strcpy(a0, kPressureId);
    std::strcpy(a3, kTempId);
    char* args[5] = {a0, a1, a2, a3, a4};
    modify->add_compute(5, args);
    ip = modify->find_compute(kPressureId);
  }
  return ip;
}

void FixSinterExplicit::setTimestep(double dt) {
  // the elapsed time LIGGGHTS keeps, up to now, at the old step
  update->atime += (update->ntimestep - update->atimestep) * update->dt;
  update->atimestep = update->ntimestep;
  update->dt = dt;
  if (force->pair) force->pair->reset_dt();
  for (int i = 0; i < modify->nfix; ++i) modify->fix[i]->reset_dt();
}

void FixSinterExplicit::applyBoxRate() {
  const double c = stop_ == kRunning ? box_.rate() : 0.0;
  for (int a = 0; a < 3; ++a) {
    domain->h_rate[a] = -c * domain->prd[a];
    domain->h_ratelo[a] = -0.5 * domain->h_rate[a];
  }
  for (int a = 3; a < 6; ++a) domain->h_rate[a] = 0.0;
}

double FixSinterExplicit::currentPressure() {
  // evaluated afresh: a cached value of the same step number may be from
  // before a change between two runs (the sweep's `run 0` before the start)
  return pressure_->compute_scalar();
}

void FixSinterExplicit::setup(int) {
  raisedAtRunStart_ = raisedTotal_;
  if (startTime_ < 0.0) return;  // not started: a `run 0` before the schedule is set
  if (!started_) {
    started_ = true;
    time_ = startTime_;
    stepInSegment_ = 0;
    planSegment(currentPressure());
  } else {
    setTimestep(dt_);
  }
  applyBoxRate();
  // the first sample of the next segment half, if it is the coming step
  if (stepInSegment_ + 1 > options_.segment() - options_.segment() / 2)
    pressure_->addstep(update->ntimestep + 1);
}

// One segment's plan from the state at its start (positions, contact history
// and neighbour lists of the last force evaluation): dt, S_i, box rate.
void FixSinterExplicit::planSegment(double pressure) {
  const int nlocal = atom->nlocal;
  double** x = atom->x;
  double** v = atom->v;
  double* radius = atom->radius;
  double* rmass = atom->rmass;
  double* density = atom->density;
  int* type = atom->type;
  int* mask = atom->mask;

  const double dt = options_.eps * time_;
  const double segTime = dt * options_.segment();

  // per particle: D_i, K_i of the necks predicted for the segment end;
  // globally: B = sum eta_n l^2 and sigma_s = sum F_s l of the present necks
  std::vector<double> damping(nlocal, 0.0), elastic(nlocal, 0.0), mass(nlocal);
  double sums[3] = {0.0, 0.0, 0.0};  // B V 3, sigma V 3, lens volume
  NeighList* list = pair_->list;
  NeighList* hist = pair_->listgranhistory;
  if (!list) fail("the pair style has no neighbour list");
  const int dnum = pair_->dnum();
  double** firsthist = hist ? hist->firstdouble : nullptr;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    if (i >= nlocal) continue;
    const int* jlist = list->firstneigh[i];
    const double* allHist = firsthist ? firsthist[i] : nullptr;
    for (int jj = 0; jj < list->numneigh[i]; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      sinter::ContactGeometry g;
      if (!sinter::contactGeometry(x[i], x[j], radius[i], radius[j], g)) continue;
      // a contact with a ghost is listed by both owners: half each
      const double w = j < nlocal ? 1.0 : 0.5;
      const double rStar = sinter::effectiveRadius(radius[i], radius[j]);
      const double stored =
          (allHist && law_.neckOffset >= 0) ? allHist[dnum * jj + law_.neckOffset] : 0.0;
      const sinter::PairLaw& pl = law_.table->law(type[i], type[j]);
      const auto now = sinter::explicit_scheme::contactMechanics(pl, rStar, g.overlap, stored, 0.0);
      const auto next =
          sinter::explicit_scheme::contactMechanics(pl, rStar, g.overlap, stored, segTime);
      damping[i] += next.normalViscosity + next.tangentialViscosity;
      elastic[i] += next.stiffness;
      if (j < nlocal) {
        damping[j] += next.normalViscosity + next.tangentialViscosity;
        elastic[j] += next.stiffness;
      }
      const double l = g.distance;
      sums[0] += w * now.normalViscosity * l * l;
      if (!now.capped) sums[1] += w * sinter::drivingForce(rStar, pl.surfaceEnergy) * l;
      sums[2] += w * sinter::explicit_scheme::lensVolume(radius[i], radius[j], l);
    }
  }
  double all[3];
  MPI_Allreduce(sums, all, 3, MPI_DOUBLE, MPI_SUM, world);
  const double volume = domain->xprd * domain->yprd * domain->zprd;
  viscousBound_ = all[0] / (3.0 * volume);
  sigma_ = all[1] / (3.0 * volume);
  if (sigma0_ < 0.0) sigma0_ = sigma_;

  for (int i = 0; i < nlocal; ++i) mass[i] = rmass[i] / scaling_[i];  // the real masses
  MPI_Comm mpiComm = world;
  std::vector<double> S = sinter::explicit_scheme::massScaling(
      dt, nlocal, mass.data(), type, atom->ntypes, damping.data(), elastic.data(),
      options_.stability, options_.massContrast, [mpiComm](std::vector<double>& values) {
        std::vector<double> out(values.size());
        MPI_Allreduce(values.data(), out.data(), static_cast<int>(values.size()), MPI_DOUBLE,
                      MPI_MAX, mpiComm);
        values.swap(out);
      });

  // the box rate for zero mean stress, and its change as an affine kick
  const double oldRate = box_.rate();
  const double newRate =
      box_.update(pressure, viscousBound_, segTime, time_, time_ + segTime, sigma_);
  const double kick = newRate - oldRate;

  const bool first = segments_ == 0 && dt_ == 0.0;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    // a growing S keeps the momentum (keeping the velocity would pump energy
    // into the weakly damped elastic modes); a falling one the velocity
    if (!first) {
      const double keep = std::min(1.0, scaling_[i] / S[i]);
      for (int a = 0; a < 3; ++a) v[i][a] *= keep;
    }
    // mass and density alike: the true volume m_i / rho_i stays
    const double realDensity = density[i] / scaling_[i];
    rmass[i] = S[i] * mass[i];
    density[i] = S[i] * realDensity;
    scaling_[i] = S[i];
    if (kick != 0.0) {
      for (int a = 0; a < 3; ++a) {
        const double lo = domain->boxlo[a], hi = domain->boxhi[a];
        const double xa = std::max(lo, std::min(hi, x[i][a]));
        v[i][a] += -kick * (xa - 0.5 * (lo + hi));
      }
    }
  }
  // the ghosts carry the new masses too: the pair style's m_eff (stability
  // guard, Hertz dashpots) reads them; LIGGGHTS sends rmass only when it
  // re-neighbours, where the driver's per-segment `run` did
  comm->forward_comm_fix(this);
  // no net momentum (as `velocity all zero linear`)
  double p[4] = {0.0, 0.0, 0.0, 0.0}, pAll[4];
  for (int i = 0; i < nlocal; ++i) {
    for (int a = 0; a < 3; ++a) p[a] += rmass[i] * v[i][a];
    p[3] += rmass[i];
  }
  MPI_Allreduce(p, pAll, 4, MPI_DOUBLE, MPI_SUM, world);
  if (pAll[3] > 0.0)
    for (int i = 0; i < nlocal; ++i)
      for (int a = 0; a < 3; ++a) v[i][a] -= pAll[a] / pAll[3];

  // S statistics (f_explicit[7..9]): the median over all particles
  {
    int n = nlocal;
    std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
    for (int k = 1; k < comm->nprocs; ++k) displs[k] = displs[k - 1] + counts[k - 1];
    const int total = displs.back() + counts.back();
    std::vector<double> allS(total);
    MPI_Allgatherv(S.data(), n, MPI_DOUBLE, allS.data(), counts.data(), displs.data(),
                   MPI_DOUBLE, world);
    if (total > 0) {
      std::sort(allS.begin(), allS.end());
      sMin_ = allS.front();
      sMax_ = allS.back();
      sMedian_ = total % 2 ? allS[total / 2] : 0.5 * (allS[total / 2 - 1] + allS[total / 2]);
    }
  }
  rhoLens_ = 0.0;
  {
    double vs = 0.0, vsAll = 0.0;
    for (int i = 0; i < nlocal; ++i) vs += 4.0 / 3.0 * sinter::kPi * radius[i] * radius[i] * radius[i];
    MPI_Allreduce(&vs, &vsAll, 1, MPI_DOUBLE, MPI_SUM, world);
    rhoLens_ = (vsAll - all[2]) / volume;
  }
  pressureAvg_ = pressure;
  dt_ = dt;
  setTimestep(dt);
}

// Velocity Verlet as fix nve/sphere, with the scaled masses: a half kick of
// the velocities and spins, the drift, and the second half kick.
void FixSinterExplicit::initial_integrate(int) {
  if (!started_ || stop_ != kRunning) return;
  halfKick();
  const double dtv = update->dt;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit)
      for (int a = 0; a < 3; ++a) atom->x[i][a] += dtv * atom->v[i][a];
}

void FixSinterExplicit::final_integrate() {
  if (!started_ || stop_ != kRunning) return;
  applyRaises();
  halfKick();
}

// How often the guard acted in this run (a line of the log, not an error:
// it is part of the scheme).
void FixSinterExplicit::post_run() {
  const double raised = raisedTotal_ - raisedAtRunStart_;
  if (comm->me != 0 || !(raised > 0.0)) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "sinter/explicit: the stability guard raised the scaled masses of %.0f "
                "particles in this run (%.0f since the fix was created)\n",
                raised, raisedTotal_);
  if (screen) std::fputs(text, screen);
  if (logfile) std::fputs(text, logfile);
}

bool FixSinterExplicit::raiseMasses(int i, int j, double factor) {
  if (!started_ || stop_ != kRunning) return false;
  const int nlocal = atom->nlocal;
  if (static_cast<int>(raise_.size()) < nlocal) raise_.resize(nlocal, 1.0);
  // a ghost j is raised by its owner, which computes the same contact
  // (newton off)
  for (int k : {i, j}) {
    if (k < 0 || k >= nlocal) continue;
    if (raise_[k] == 1.0) raised_.push_back(k);
    raise_[k] = std::max(raise_[k], factor);
  }
  return true;
}

// S_i, rmass and density times the factor; v and omega divided by it (the
// momentum and the spin's angular momentum stay: I ~ rmass); the ghosts get
// the new masses for the next force pass.
void FixSinterExplicit::applyRaises() {
  double count = static_cast<double>(raised_.size()), all = 0.0;
  for (int i : raised_) {
    const double q = raise_[i];
    scaling_[i] *= q;
    atom->rmass[i] *= q;
    atom->density[i] *= q;
    for (int a = 0; a < 3; ++a) {
      atom->v[i][a] /= q;
      atom->omega[i][a] /= q;
    }
    raise_[i] = 1.0;
  }
  raised_.clear();
  MPI_Allreduce(&count, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  if (all > 0.0) {
    raisedTotal_ += all;
    comm->forward_comm_fix(this);
  }
}

void FixSinterExplicit::halfKick() {
  const double dtf = 0.5 * update->dt * force->ftm2v;
  const double dtfrotate = dtf / sinter::kSphereInertiaFactor;
  double** v = atom->v;
  double** f = atom->f;
  double** omega = atom->omega;
  double** torque = atom->torque;
  double* radius = atom->radius;
  double* rmass = atom->rmass;
  int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    for (int a = 0; a < 3; ++a) v[i][a] += dtfm * f[i][a];
    const double dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i]);
    for (int a = 0; a < 3; ++a) omega[i][a] += dtirotate * torque[i][a];
  }
}

double FixSinterExplicit::massDensity() const {
  double vol = 0.0, all = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) vol += atom->rmass[i] / atom->density[i];
  MPI_Allreduce(&vol, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all / (domain->xprd * domain->yprd * domain->zprd);
}

void FixSinterExplicit::end_of_step() {
  if (!started_ || stop_ != kRunning) return;
  const int n = options_.segment();
  time_ += update->dt;
  ++stepInSegment_;
  // the pressure of the segment's second half, before the box moves (as fix
  // ave/time before fix deform in the driver)
  if (stepInSegment_ > n - n / 2) {
    pressureSum_ += currentPressure();
    ++pressureSamples_;
  }
  // the box: L <- L exp(-c dt) about its centre, as fix deform trate -c
  // (remap v: the atoms move by their own velocities, the images with the box)
  const double c = box_.rate();
  if (c != 0.0) {
    const double factor = std::exp(-c * update->dt);
    for (int a = 0; a < 3; ++a) {
      const double mid = 0.5 * (domain->boxlo[a] + domain->boxhi[a]);
      const double half = 0.5 * (domain->boxhi[a] - domain->boxlo[a]) * factor;
      domain->boxlo[a] = mid - half;
      domain->boxhi[a] = mid + half;
    }
    domain->set_global_box();
    domain->set_local_box();
  }
  if (stepInSegment_ >= n) {
    ++segments_;
    stepInSegment_ = 0;
    const double pAvg = pressureSamples_ > 0 ? pressureSum_ / pressureSamples_ : 0.0;
    pressureSum_ = 0.0;
    pressureSamples_ = 0;
    if (stopDensity_ > 0.0 && (stopOnLens_ ? lensDensity() : massDensity()) >= stopDensity_)
      stop_ = kDensity;
    else if (endTime_ > 0.0 && time_ >= endTime_)
      stop_ = kEndTime;
    if (stop_ == kRunning) {
      planSegment(pAvg);
      if (sigma_ < 1e-3 * sigma0_) stop_ = kSinteringEnded;
    } else {
      pressureAvg_ = pAvg;
    }
  }
  applyBoxRate();
  if (stop_ == kRunning && stepInSegment_ + 1 > n - n / 2)
    pressure_->addstep(update->ntimestep + 1);
}

double FixSinterExplicit::lensDensity() const {
  // the lens-corrected density of the present contacts (docs/model.md §7)
  const int nlocal = atom->nlocal;
  double** x = atom->x;
  double* radius = atom->radius;
  double sums[2] = {0.0, 0.0}, all[2];
  for (int i = 0; i < nlocal; ++i) sums[0] += 4.0 / 3.0 * sinter::kPi * radius[i] * radius[i] * radius[i];
  NeighList* list = pair_->list;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    if (i >= nlocal) continue;
    for (int jj = 0; jj < list->numneigh[i]; ++jj) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      sinter::ContactGeometry g;
      if (!sinter::contactGeometry(x[i], x[j], radius[i], radius[j], g)) continue;
      sums[1] += (j < nlocal ? 1.0 : 0.5) *
                 sinter::explicit_scheme::lensVolume(radius[i], radius[j], g.distance);
    }
  }
  MPI_Allreduce(sums, all, 2, MPI_DOUBLE, MPI_SUM, world);
  return (all[0] - all[1]) / (domain->xprd * domain->yprd * domain->zprd);
}

double FixSinterExplicit::compute_vector(int n) {
  // LIGGGHTS passes k - 1 for f_explicit[k]
  switch (n) {
    case 0: return time_;
    case 1: return dt_;
    case 2: return static_cast<double>(segments_);
    case 3: return box_.rate();
    case 4: return pressureAvg_;
    case 5: return sigma_;
    case 6: return sMin_;
    case 7: return sMedian_;
    case 8: return sMax_;
    case 9: return static_cast<double>(stop_);
    case 10: return massDensity();
    case 11: return rhoLens_;
    case 12: return viscousBound_;
    case 13: return started_ ? 1.0 : 0.0;
    case 14: return raisedTotal_;
    default: return 0.0;
  }
}

int FixSinterExplicit::modify_param(int narg, char** arg) {
  const auto number = [&](const char* what) {
    if (narg < 2) fail(std::string("fix_modify explicit ") + arg[0] + " needs " + what);
    return force->numeric(FLERR, arg[1]);
  };
  if (std::strcmp(arg[0], "startTime") == 0) {
    const double t = number("the physical start time t0 [s] (> 0)");
    if (!(t > 0.0)) fail("fix_modify explicit startTime must be > 0 (dt = eps t)");
    if (started_) fail("fix_modify explicit startTime: the scheme has started already");
    startTime_ = t;
    return 2;
  }
  if (std::strcmp(arg[0], "endTime") == 0) {
    const double t = number("a physical end time [s] (0: none)");
    if (!(t >= 0.0)) fail("fix_modify explicit endTime must be >= 0");
    endTime_ = t;
    if (stop_ == kEndTime && (t == 0.0 || time_ < t)) stop_ = kRunning;
    return 2;
  }
  if (std::strcmp(arg[0], "stopDensity") == 0) {
    const double rho = number("a relative density in (0, 1] (0: none) and 'mass' or 'lens'");
    if (!(rho >= 0.0 && rho <= 1.0)) fail("fix_modify explicit stopDensity must be in [0, 1]");
    if (narg < 3 || (std::strcmp(arg[2], "mass") != 0 && std::strcmp(arg[2], "lens") != 0))
      fail("fix_modify explicit stopDensity needs its measure after the value: mass (sum m_i/rho_i "
           "over the box) or lens (spheres minus their lenses over the box)");
    stopDensity_ = rho;
    stopOnLens_ = std::strcmp(arg[2], "lens") == 0;
    return 3;
  }
  return 0;
}

double FixSinterExplicit::memory_usage() { return atom->nmax * sizeof(double); }

void FixSinterExplicit::grow_arrays(int nmax) {
  memory->grow(scaling_, nmax, "sinter/explicit:scaling");
}

void FixSinterExplicit::copy_arrays(int i, int j, int) { scaling_[j] = scaling_[i]; }

void FixSinterExplicit::set_arrays(int i) { scaling_[i] = 1.0; }

int FixSinterExplicit::pack_comm(int n, int* list, double* buf, int, int*) {
  for (int k = 0; k < n; ++k) {
    buf[2 * k] = atom->rmass[list[k]];
    buf[2 * k + 1] = atom->density[list[k]];
  }
  return 2;  // LIGGGHTS 3.8's forward_comm_fix wants the values per atom
}

void FixSinterExplicit::unpack_comm(int n, int first, double* buf) {
  for (int k = 0; k < n; ++k) {
    atom->rmass[first + k] = buf[2 * k];
    atom->density[first + k] = buf[2 * k + 1];
  }
}

// The scalars of the restart state, as pointers to the members (one list
// for writing and reading, so that the two cannot disagree).
template <class Visit>
static void stateScalars(Visit&& visit, bool& started, double& startTime, double& endTime,
                         double& stopDensity, bool& stopOnLens, double& time, double& dt,
                         int& stepInSegment, long& segments, int& stop, double& pressureSum,
                         int& pressureSamples, double& pressureAvg, double& sigma, double& sigma0,
                         double& viscousBound, double& sMin, double& sMedian, double& sMax,
                         double& rhoLens, double& boxRate, double& boxKappa, int& boxSign) {
  visit(started); visit(startTime); visit(endTime); visit(stopDensity); visit(stopOnLens);
  visit(time); visit(dt); visit(stepInSegment); visit(segments); visit(stop);
  visit(pressureSum); visit(pressureSamples); visit(pressureAvg); visit(sigma); visit(sigma0);
  visit(viscousBound); visit(sMin); visit(sMedian); visit(sMax); visit(rhoLens);
  visit(boxRate); visit(boxKappa); visit(boxSign);
}

namespace {
struct Writer {
  std::vector<double>& out;
  void operator()(bool& b) { out.push_back(b ? 1.0 : 0.0); }
  void operator()(double& d) { out.push_back(d); }
  void operator()(int& i) { out.push_back(static_cast<double>(i)); }
  void operator()(long& i) { out.push_back(static_cast<double>(i)); }
};
struct Reader {
  const double* in;
  void operator()(bool& b) { b = *in++ != 0.0; }
  void operator()(double& d) { d = *in++; }
  void operator()(int& i) { i = static_cast<int>(*in++); }
  void operator()(long& i) { i = static_cast<long>(*in++); }
};
}  // namespace

void FixSinterExplicit::write_restart(FILE* fp) {
  std::vector<double> state = {kStateMagic, static_cast<double>(options_.segment())};
  double rate = box_.rate(), kappa = box_.kappa();
  int sign = box_.lastSign();
  stateScalars(Writer{state}, started_, startTime_, endTime_, stopDensity_, stopOnLens_, time_,
               dt_, stepInSegment_, segments_, stop_, pressureSum_, pressureSamples_,
               pressureAvg_, sigma_, sigma0_, viscousBound_, sMin_, sMedian_, sMax_, rhoLens_,
               rate, kappa, sign);
  // S_i by tag, gathered on rank 0 (one nonzero term per tag: the sum is exact)
  const int nlocal = atom->nlocal;
  int* tag = atom->tag;
  int maxLocal = 0, maxTag = 0;
  for (int i = 0; i < nlocal; ++i) maxLocal = std::max(maxLocal, tag[i]);
  MPI_Allreduce(&maxLocal, &maxTag, 1, MPI_INT, MPI_MAX, world);
  std::vector<double> local(maxTag, 0.0), all(comm->me == 0 ? maxTag : 0, 0.0);
  for (int i = 0; i < nlocal; ++i) local[tag[i] - 1] = scaling_[i];
  MPI_Reduce(local.data(), comm->me == 0 ? all.data() : nullptr, maxTag, MPI_DOUBLE, MPI_SUM, 0,
             world);
  if (static_cast<int>(state.size()) != kStateHeader - 1) fail("restart state layout (internal)");
  state.push_back(static_cast<double>(maxTag));
  if (comm->me == 0) {
    state.insert(state.end(), all.begin(), all.end());
    const int size = static_cast<int>(state.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(state.data(), sizeof(double), state.size(), fp);
  }
}

void FixSinterExplicit::restoreState(const char* raw) {
  const double* data = reinterpret_cast<const double*>(raw);
  if (data[0] != kStateMagic)
    fail("the restart file's state of fix explicit has an unknown layout (written by another "
         "version of the plugin): start the run from its data file");
  if (static_cast<int>(data[1]) != options_.segment() && data[2 + 7] != 0.0) {
    std::ostringstream s;  // (no std::to_string: its digit table would be exported)
    s << "explicitSegmentSteps differs from the restart file's (" << static_cast<int>(data[1])
      << ") inside a segment";
    fail(s.str());
  }
  double rate = 0.0, kappa = 0.0;
  int sign = 0;
  stateScalars(Reader{data + 2}, started_, startTime_, endTime_, stopDensity_, stopOnLens_,
               time_, dt_, stepInSegment_, segments_, stop_, pressureSum_, pressureSamples_,
               pressureAvg_, sigma_, sigma0_, viscousBound_, sMin_, sMedian_, sMax_, rhoLens_,
               rate, kappa, sign);
  box_ = sinter::explicit_scheme::BoxController(options_.boxGain, options_.rateExponent);
  box_.restore(rate, kappa, sign);
  const int maxTag = static_cast<int>(data[kStateHeader - 1]);
  const double* scaling = data + kStateHeader;
  int missing = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int t = atom->tag[i];
    if (t < 1 || t > maxTag || !(scaling[t - 1] > 0.0)) {
      ++missing;
      continue;
    }
    scaling_[i] = scaling[t - 1];
  }
  int missingAll = 0;
  MPI_Allreduce(&missing, &missingAll, 1, MPI_INT, MPI_SUM, world);
  if (missingAll > 0) {
    std::ostringstream s;
    s << missingAll << " atoms have no mass scaling in the restart file's state "
      << "of fix explicit (atoms added after it was written?)";
    fail(s.str());
  }
  // LIGGGHTS 3.8 restart files hold no time step: the one of the segment
  // (setup() sets it again and tells the pair style and the fixes)
  if (started_) update->dt = dt_;
  // the box velocity: the setup of the next run gives it to the ghost images
  // (deform_vremap) before the fix's setup(), as in the run that wrote the
  // file, where it was left from the run before (a fresh Domain has 0)
  if (started_) applyBoxRate();
  // LIGGGHTS' Modify::setup() gives every atom set_arrays() (S_i = 1) at the
  // first run of a fix that was just created with create_attribute, unless
  // the fix took its state from a restart file (as Modify::add_fix marks it)
  recent_restart = 1;
}

int FixSinterExplicit::pack_exchange(int i, double* buf) {
  buf[0] = scaling_[i];
  return 1;
}

int FixSinterExplicit::unpack_exchange(int nlocal, double* buf) {
  scaling_[nlocal] = buf[0];
  return 1;
}

}  // namespace Sintering
}  // namespace LIGGGHTS
