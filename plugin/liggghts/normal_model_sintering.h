/* Normal sintering model for LIGGGHTS 3.8: `pair_style gran model sintering`.
   The law itself is in sintering_law.h (pure C++); this adapter only maps
   LIGGGHTS' contact data onto it and the result back. Dual use: the
   NORMAL_MODEL line below is what LIGGGHTS' `Make.sh models` picks up when the
   file is copied into a source tree; the plugin's CMake generates the same
   style headers from the installed ones. */
#ifdef NORMAL_MODEL
NORMAL_MODEL(SINTERING,sintering,40)
#else
#ifndef NORMAL_MODEL_SINTERING_H_
#define NORMAL_MODEL_SINTERING_H_

#include <sstream>

#include "contact_models.h"
#include "normal_model_base.h"
#include "comm.h"
#include "error.h"
#include "neighbor.h"

#include "cap_law_setting.h"
#include "sintering_contact_checks.h"
#include "sintering_error.h"
#include "fix_sinter_time.h"
#include "fix_sinter_volume.h"
#include "sintering_integrator_extension.h"
#include "sintering_law.h"
#include "sintering_property_table.h"
#include "sintering_free_surface.h"
#include "sintering_volume.h"

namespace LIGGGHTS {
namespace ContactModels {

template<>
class NormalModel<SINTERING> : public NormalModelBase {
 public:
  static const int MASK = CM_REGISTER_SETTINGS | CM_CONNECT_TO_PROPERTIES |
                          CM_SURFACES_INTERSECT | CM_SURFACES_CLOSE | CM_BEGIN_PASS;

  // History is registered here, not in postSettings: after read_restart
  // LIGGGHTS rebuilds the model from its hash without calling the settings.
  NormalModel(LAMMPS* lmp, IContactHistorySetup* hsetup, ContactModelBase* cmb)
      : NormalModelBase(lmp, hsetup, cmb),
        table_(lmp, cmb->is_wall()),
        checks_(lmp, cmb->is_wall()),
        isWall_(cmb->is_wall()),
        neckOffset_(hsetup->add_history_value("sinteringNeckRadiusSq", "0")),
        frozenOffset_(hsetup->add_history_value("sinteringFrozenOverlap", "0")) {
    cmb->add_history_offset("sinteringNeckRadiusSq", neckOffset_);
    // integrators (docs/implicit.md) move the particles of the pair style only
    if (!cmb->is_wall()) integrators_ = Sintering::createSinteringIntegrators(lmp);
  }

  void registerSettings(Settings& settings) {
    settingsGiven_ = true;
    settings.registerOnOff("neckMemory", options_.neckMemory, true);
    settings.registerOnOff("directDiffusion", directDiffusion_, false);
    settings.registerOnOff("massConservation", massConservation_, false);
    settings.registerDoubleSetting("poreClosureRamp", poreClosureRamp_, 0.0);
    Sintering::registerCapLaw(lmp, settings, options_.capLaw, capLawParserSink_);
    checks_.registerSettings(settings);
    for (auto& integrator : integrators_) integrator->registerSettings(settings);
  }
  void postSettings(IContactHistorySetup*, ContactModelBase*) {
    if (isWall_ && massConservation_)
      Sintering::failAll(lmp, "fix wall/gran model sintering: massConservation is a keyword of the "
                              "pair style; wall contacts are not counted in a particle's volume "
                              "(docs/model.md §1.4)");
    if (!(poreClosureRamp_ >= 0.0 && poreClosureRamp_ <= 1.0)) {
      std::ostringstream s;
      s << "pair gran model sintering: poreClosureRamp is " << poreClosureRamp_
        << " (free-surface fraction): it must be in [0, 1]";
      Sintering::failAll(lmp, s.str());
    }
    if (poreClosureRamp_ > 0.0 && !massConservation_)
      Sintering::failAll(lmp, "pair gran model sintering: poreClosureRamp needs massConservation on "
                              "(the free surface is that of the truncated spheres, docs/model.md §2.6.5)");
    if (!isWall_)
      if (auto* volume = Sintering::FixSinterVolume::follow(lmp, massConservation_))
        volume->trackFreeSurface(poreClosureRamp_ > 0.0);
    for (auto& integrator : integrators_) integrator->afterSettings();
  }

  void connectToProperties(PropertyRegistry&) {
    // the physical time across restarts, before anything evaluates a
    // temperature written in `time`
    if (!isWall_) Sintering::FixSinterTime::keepTime(lmp);
    if (!settingsGiven_ && comm->me == 0)
      error->warning(FLERR,
                     "sintering model recreated from a restart file: its keywords (neckMemory, "
                     "directDiffusion, massConservation, capLaw, tangentialRotation) are at their defaults; repeat the "
                     "pair_style line after read_restart to keep them");
    table_.connect(directDiffusion_, options_.capLaw);
    // surfacesClose() is only called inside this distance; it is where a
    // neck that was pulled apart is forgotten.
    neighbor->register_contact_dist_factor(1.01);
    Sintering::SinteringPairLaw law;
    law.table = &table_;
    law.lawOptions = options_;
    law.neckOffset = neckOffset_;
    law.frozenOffset = frozenOffset_;
    bool integrated = false;
    Sintering::StabilityResponder* responder = nullptr;
    for (auto& integrator : integrators_) {
      integrator->connect(law);
      integrated = integrated || integrator->integratesParticles();
      if (!responder) responder = integrator->stabilityResponder();
    }
    checks_.connect(integrated, responder);
    if (massConservation_ && integrated)
      Sintering::failAll(lmp, "pair gran model sintering: massConservation on is not supported with "
                              "the implicit integrator (its step assumes fixed radii)");
  }

  double stressStrainExponent() { return 1.0; }

  void beginPass(SurfacesIntersectData&, ForceData&, ForceData&) {
    table_.refreshForStep();
    volume_ = poreClosureRamp_ > 0.0 ? Sintering::FixSinterVolume::find(lmp) : nullptr;
  }
  // pair style only (walls have no passes): after the setup pass of a run,
  // the stable step of the packing
  void endPass(SurfacesIntersectData&, ForceData&, ForceData&) { checks_.endPass(); }

  void surfacesIntersect(SurfacesIntersectData& sidata, ForceData& i_forces, ForceData& j_forces) {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
    table_.refreshForStep();  // walls have no beginPass
    if (sidata.is_wall) table_.checkWallType(sidata.jtype);
    checks_.checkOverlap(sidata, sidata.contact_history[neckOffset_]);

    const sinter::PairLaw& law = table_.law(sidata.itype, sidata.jtype);
    const double rStar = sinter::effectiveRadius(
        sidata.radi, sidata.is_wall ? sinter::kWallRadius : sidata.radj);
    double& storedNeck = sidata.contact_history[neckOffset_];
    double& storedFrozen = sidata.contact_history[frozenOffset_];

    // LIGGGHTS: en points from j to i and vn < 0 while approaching; the core
    // uses n = -en, so the approach velocity is -vn.
    // the neck: of the overlap, or of the two truncated spheres (docs/model.md §1.4)
    sinter::NeckGeometry neck =
        massConservation_ && !sidata.is_wall
            ? sinter::truncatedSphereNeck(sidata.radi, sidata.radj,
                                          sidata.radi + sidata.radj - sidata.deltan,
                                          law.maxOverlapFactor)
            : sinter::overlapNeck(rStar, sidata.deltan, law.maxOverlapFactor);
    // the end of sintering at pore closure (docs/model.md §2.6.5)
    if (volume_ && !sidata.is_wall)
      neck.drivingFraction = sinter::poreDrivingFraction(
          std::min(volume_->freeSurface(sidata.i), volume_->freeSurface(sidata.j)),
          poreClosureRamp_);
    const sinter::NormalContact c = sinter::evaluateNormal(law, rStar, sidata.deltan, -sidata.vn,
                                                           storedNeck, options_, neck,
                                                           sidata.meff, storedFrozen);
    // max() is idempotent, so the setup pass of a run may store too
    // (shearupdate is 0 there): a neck that shrinks in step 1 is kept.
    if (sidata.computeflag) {
      storedNeck = c.storedNeckRadiusSq;
      storedFrozen = c.frozenOverlap;
    }

    // Core: > 0 attracts i towards j. LIGGGHTS: Fn > 0 pushes i along en.
    const double Fn = -c.forceAlongN;
    sidata.Fn = Fn;
    sidata.kn = 0.0;
    sidata.kt = c.tangentialStiffness;      // > 0 only for the cold Hertz-Mindlin contact
    sidata.gamman = c.normalViscosity;
    sidata.gammat = c.tangentialViscosity;  // both read by TangentialModel<TANGENTIAL_SINTERING>
    checks_.observeDashpot(sidata, c.normalViscosity, c.tangentialViscosity);

    const double scale = sidata.is_wall ? sidata.area_ratio : 1.0;
    for (int k = 0; k < 3; ++k) {
      const double f = Fn * sidata.en[k];
      i_forces.delta_F[k] += scale * f;
      if (!sidata.is_wall) j_forces.delta_F[k] -= f;
    }
  }

  // Near but not touching: the neck is broken, forget it. Not setting the
  // contact flag lets LIGGGHTS drop the history at the next rebuild.
  void surfacesClose(SurfacesCloseData& scdata, ForceData&, ForceData&) {
    if (!scdata.contact_history) return;
    scdata.contact_history[neckOffset_] = 0.0;
    scdata.contact_history[frozenOffset_] = 0.0;
  }

 private:
  Sintering::SinteringPropertyTable table_;
  Sintering::SinteringContactChecks checks_;
  bool isWall_;
  int neckOffset_;
  int frozenOffset_;  // overlap the cold Hertz-Mindlin contact is about
  sinter::LawOptions options_;
  double capLawParserSink_ = 0.0;  // see cap_law_setting.h
  bool directDiffusion_ = false;
  bool massConservation_ = false;  // radii from the particles' volumes (fix sinter/volume)
  double poreClosureRamp_ = 0.0;   // free-surface fraction below which F_s falls (0: off)
  Sintering::FixSinterVolume* volume_ = nullptr;  // set per pass when poreClosureRamp > 0
  bool settingsGiven_ = false;  // false after read_restart without a pair_style line
  std::vector<std::unique_ptr<Sintering::SinteringIntegratorExtension>> integrators_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // NORMAL_MODEL_SINTERING_H_
#endif
