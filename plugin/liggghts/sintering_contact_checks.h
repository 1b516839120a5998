// What the normal sintering model checks at every contact, besides the
// parameters (those are sintering_property_table.h's):
//  - the overlap: a sintering contact needs distinct centres and starts from
//    an overlap xi below the smaller radius, xi < min(r_i, r_j) (a wall:
//    xi < r_i); beyond it the neck and the lever arms of docs/model.md §1
//    have no meaning, and coincident centres give LIGGGHTS a NaN normal.
//    Coincident centres, and a contact without a sintered neck (stored neck
//    0) beyond the radius, are an error naming the two atoms, before anything
//    is computed from it. A neck that sintering itself drove past the radius
//    (the spheres keep their radii, docs/model.md §1) is warned about once per
//    run: the run's geometry has left the model's range, but stopping a long
//    run at its end would lose it.
//  - the explicit stability of the viscous dashpot (docs/model.md §5,
//    plugin/core/sintering_stability.h): a contact whose eta/m_eff exceeds
//    2/dt is an error (or, with `stabilityCheck warn`, one warning per run)
//    naming the atoms, the limit and the mass scaling that would be stable.
//    Off while the implicit integrator moves the particles. With an
//    integrator that responds (the explicit scheme, a StabilityResponder of
//    sintering_integrator_extension.h) a contact past the responder's limit
//    is handed to it instead: it raises the masses within the step.
// Per contact this costs a compare (overlap), two divisions, the tangential
// velocity and two compares (dashpot); the messages are composed out of line.
#pragma once

#include <algorithm>

#include "contact_interface.h"
#include "pointers.h"
#include "settings.h"
#include "update.h"

#include "sintering_contact.h"
#include "sintering_integrator_extension.h"
#include "sintering_stability.h"

namespace LIGGGHTS {
namespace Sintering {

using ContactModels::SurfacesIntersectData;

class SinteringContactChecks : protected LAMMPS_NS::Pointers {
 public:
  SinteringContactChecks(LAMMPS_NS::LAMMPS* lmp, bool isWall);

  // `stabilityCheck on|off`, `stabilityWarnOnly on|off`; also reads
  // `tangentialRotation` (the rotational mode is stiffer).
  void registerSettings(Settings& settings);
  // At every init: a new run reports its stable step again and may warn
  // again. integrated: an integrator of the pair style (the implicit one)
  // moves the particles, the guard is off. responder: an integrator that
  // raises masses instead (or null).
  void connect(bool integrated, StabilityResponder* responder = nullptr);

  // storedNeckRadiusSq: the contact's history before this step (0: no neck yet)
  inline void checkOverlap(const SurfacesIntersectData& sidata, double storedNeckRadiusSq) {
    const double smaller = sidata.is_wall ? sidata.radi : std::min(sidata.radi, sidata.radj);
    if (!(sidata.deltan < smaller))  // also catches NaN
      overlapBeyondRadius(sidata, smaller, storedNeckRadiusSq);
  }

  inline void observeDashpot(const SurfacesIntersectData& sidata, double etaNormal,
                             double etaTangential) {
    if (!guardActive_) return;
    const double inverseMass = 1.0 / sidata.meff;
    double inverseMassRotational = 0.0;
    if (rotation_) {
      inverseMassRotational = inverseMass + sinter::rotationalInverseMass(
          sidata.mi, sidata.radi, sinter::leverArm(sidata.radi, sidata.deltan));
      if (!sidata.is_wall)
        inverseMassRotational += sinter::rotationalInverseMass(
            sidata.mj, sidata.radj, sinter::leverArm(sidata.radj, sidata.deltan));
    }
    // A tangential mode without motion cannot grow; it counts as soon as it
    // carries more than rounding.
    if (!hasTangentialMotion(sidata)) etaTangential = 0.0;
    const sinter::DashpotRate r =
        sinter::largestDashpotRate(etaNormal, etaTangential, inverseMass, inverseMassRotational);
    if (r.rate > largest_.rate) remember(sidata, r);
    // The setup pass only measures (the sweep sets masses and step after a
    // `run 0`); the forces of the first step are checked.
    if (update->setupflag) return;
    const double rateDt = r.rate * update->dt;
    if (responder_ && rateDt > responderLimit_ &&
        responder_->raiseMasses(sidata.i, sidata.is_wall ? -1 : sidata.j,
                                rateDt / responderLimit_))
      return;
    if (check_ && rateDt > 2.0) unstable(sidata, r);
  }

  // Pair style, end of a force pass (collective): after the setup pass of a
  // run, rank 0 prints the largest eta/m_eff and the stable step.
  void endPass();

 private:
  struct Largest {
    double rate = 0.0;
    sinter::DashpotMode mode = sinter::DashpotMode::Normal;
    int itype = 0, jtype = 0;
    double tagI = 0, tagJ = 0;  // atom IDs (tagint), as doubles for one broadcast
  };
  // Whether the tangential mode carries motion beyond rounding: |v_t| above
  // 1e-8 of the relative velocity (with spin, of the contact points, which
  // the surface model left in vtr). Two spheres on an axis keep a v_t of
  // rounding size that does not grow; an excited unstable mode grows by
  // |1 - dt eta/m_eff| > 1 per step and crosses this within tens of steps.
  inline bool hasTangentialMotion(const SurfacesIntersectData& sidata) const {
    const double n[3] = {-sidata.en[0], -sidata.en[1], -sidata.en[2]};
    double t[3];
    const double vn = sinter::relativeVelocity(sidata.v_i, sidata.v_j, n, t);
    const double vtSq = rotation_ ? sidata.vtr1 * sidata.vtr1 + sidata.vtr2 * sidata.vtr2 +
                                        sidata.vtr3 * sidata.vtr3
                                  : sinter::dot3(t, t);
    return vtSq > 0.0 && vtSq > kRoundingVelocitySq * (vn * vn + vtSq);
  }
  static constexpr double kRoundingVelocitySq = 1e-16;  // (1e-8)^2

  void remember(const SurfacesIntersectData& sidata, const sinter::DashpotRate& r);
  void overlapBeyondRadius(const SurfacesIntersectData& sidata, double smallerRadius,
                           double storedNeckRadiusSq);
  void unstable(const SurfacesIntersectData& sidata, const sinter::DashpotRate& r);

  const char* caller_;
  bool check_ = true;       // stabilityCheck
  bool warnOnly_ = false;   // stabilityWarnOnly
  bool rotation_ = false;   // tangentialRotation
  bool guardActive_ = true;
  StabilityResponder* responder_ = nullptr;
  double responderLimit_ = 2.0;
  bool reportPending_ = false;
  bool warned_ = false;
  bool overlapWarned_ = false;  // a grown neck past the radius, once per run
  Largest largest_;
};

}  // namespace Sintering
}  // namespace LIGGGHTS
