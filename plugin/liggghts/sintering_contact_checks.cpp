#include "sintering_contact_checks.h"

#include <cstdio>
#include <sstream>
#include <string>

#include <mpi.h>

#include "atom.h"
#include "comm.h"
#include "error.h"

#include "sintering_error.h"

using namespace LAMMPS_NS;

namespace LIGGGHTS {
namespace Sintering {

SinteringContactChecks::SinteringContactChecks(LAMMPS* lmp, bool isWall)
    : Pointers(lmp),
      caller_(isWall ? "fix wall/gran model sintering" : "pair gran model sintering") {}

void SinteringContactChecks::registerSettings(Settings& settings) {
  settings.registerOnOff("stabilityCheck", check_, true);
  settings.registerOnOff("stabilityWarnOnly", warnOnly_, false);
  // a second target of the tangential model's keyword
  settings.registerOnOff("tangentialRotation", rotation_, false);
}

void SinteringContactChecks::connect(bool integrated, StabilityResponder* responder) {
  // the responder acts even with `stabilityCheck off`: it is part of the
  // scheme, not a check
  guardActive_ = (check_ || responder) && !integrated;
  responder_ = responder;
  responderLimit_ = responder ? responder->limit() : 2.0;
  reportPending_ = true;
  warned_ = false;
  overlapWarned_ = false;
  largest_ = Largest();
}

namespace {
std::string contactLabel(LAMMPS* lmp, const SurfacesIntersectData& sidata) {
  std::ostringstream s;
  const tagint* tag = lmp->atom->tag;
  if (sidata.is_wall)
    s << "atom " << tag[sidata.i] << " and the wall (atom types " << sidata.itype << "-"
      << sidata.jtype << ")";
  else
    s << "atoms " << tag[sidata.i] << " and " << tag[sidata.j] << " (atom types "
      << sidata.itype << "-" << sidata.jtype << ")";
  return s.str();
}
}  // namespace

void SinteringContactChecks::remember(const SurfacesIntersectData& sidata,
                                      const sinter::DashpotRate& r) {
  largest_.rate = r.rate;
  largest_.mode = r.mode;
  largest_.itype = sidata.itype;
  largest_.jtype = sidata.jtype;
  largest_.tagI = atom->tag[sidata.i];
  largest_.tagJ = sidata.is_wall ? 0 : atom->tag[sidata.j];
}

void SinteringContactChecks::overlapBeyondRadius(const SurfacesIntersectData& sidata,
                                                 double smallerRadius,
                                                 double storedNeckRadiusSq) {
  const bool coincident = !sidata.is_wall && !(sidata.r > 0.0);
  if (!coincident && storedNeckRadiusSq > 0.0 && sidata.deltan == sidata.deltan) {
    if (overlapWarned_) return;
    overlapWarned_ = true;
    std::ostringstream w;
    w.precision(6);
    w << caller_ << ": the sintered neck of " << contactLabel(lmp, sidata)
      << " has reached an overlap of " << sidata.deltan << " m, beyond the "
      << (sidata.is_wall ? "radius " : "smaller radius ") << smallerRadius << " m (step "
      << update->ntimestep << "): the spheres keep their radii, so the geometry has left the "
      << "range of the model (docs/model.md §1); warned once per run";
    error->warning(FLERR, w.str().c_str());
    return;
  }
  std::ostringstream s;
  s.precision(6);
  s << caller_ << ": ";
  if (coincident) {
    s << contactLabel(lmp, sidata) << " have coincident centres (overlap " << sidata.deltan
      << " m, the sum of their radii): a sintering contact needs two distinct centres";
  } else {
    s << "the overlap " << sidata.deltan << " m of " << contactLabel(lmp, sidata)
      << " is not below the " << (sidata.is_wall ? "radius " : "smaller radius ")
      << smallerRadius << " m: a sintering contact cannot represent it";
  }
  s << " (step " << update->ntimestep << "; docs/model.md §1); check the initial positions";
  failOne(lmp, s.str());
}

void SinteringContactChecks::unstable(const SurfacesIntersectData& sidata,
                                      const sinter::DashpotRate& r) {
  if (warnOnly_ && warned_) return;
  const double dt = update->dt;
  std::ostringstream s;
  s.precision(3);
  s << caller_ << ": the time step " << dt << " s is beyond the explicit stability limit of the "
    << sinter::modeName(r.mode) << " dashpot of " << contactLabel(lmp, sidata) << " at step "
    << update->ntimestep << ": eta/m_eff = " << r.rate << " 1/s needs timestep < 2 m_eff/eta = "
    << sinter::stableTimestep(r.rate) << " s. Stable: a timestep below that, or the masses "
    << "(densities) scaled by a further factor >= " << sinter::stableMassScaling(r.rate, dt)
    << " (docs/model.md §5; the README's recipe for the mass scaling and the step)";
  if (!warnOnly_) {
    s << "; 'stabilityWarnOnly on' makes this a warning";
    failOne(lmp, s.str());
  }
  warned_ = true;
  s << "; warned once per run";
  error->warning(FLERR, s.str().c_str());
}

void SinteringContactChecks::endPass() {
  if (!reportPending_) return;
  reportPending_ = false;
  if (!guardActive_) return;  // the same on every rank: the keywords are
  struct {
    double rate;
    int rank;
  } local{largest_.rate, comm->me}, global{0.0, 0};
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  double which[5] = {static_cast<double>(largest_.mode), static_cast<double>(largest_.itype),
                     static_cast<double>(largest_.jtype), largest_.tagI, largest_.tagJ};
  MPI_Bcast(which, 5, MPI_DOUBLE, global.rank, world);
  if (comm->me != 0) return;
  char text[512];
  if (global.rate > 0.0)
    std::snprintf(text, sizeof text,
                  "sintering: largest eta/m_eff %.3g 1/s (%s dashpot, atom types %d-%d, atoms "
                  "%.0f %.0f); explicit stable dt < %.3g s; timestep %.3g s%s\n",
                  global.rate, sinter::modeName(static_cast<sinter::DashpotMode>(which[0])),
                  static_cast<int>(which[1]), static_cast<int>(which[2]), which[3], which[4],
                  sinter::stableTimestep(global.rate), update->dt,
                  global.rate * update->dt > 2.0 ? " (beyond the limit: the first step stops)"
                                                 : "");
  else
    std::snprintf(text, sizeof text,
                  "sintering: no sintering contact yet; no explicit stable dt to report\n");
  for (FILE* out : {screen, logfile})
    if (out) fputs(text, out);
}

}  // namespace Sintering
}  // namespace LIGGGHTS
