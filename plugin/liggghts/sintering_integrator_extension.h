// The extension point through which a time integrator enters the sintering
// pair style. The normal model (normal_model_sintering.h) knows no
// integrator: it creates one SinteringIntegratorExtension from every
// registered factory and calls its hooks at the three moments an integrator
// needs (its keywords, after `pair_style` parsed them, every init). An
// integrator compiled into the same library registers its factory at static
// initialisation, as register_sintering_styles.cpp registers the styles; the
// implicit integrator (plugin/implicit) does so when the build has
// SINTER_WITH_IMPLICIT on. Without a registered factory the model is the
// plain explicit one.
#pragma once

#include <memory>
#include <vector>

#include "settings.h"

#include "sintering_law.h"

namespace LAMMPS_NS {
class LAMMPS;
}

namespace LIGGGHTS {
namespace Sintering {

class SinteringPropertyTable;

// The law of the pair style, as the normal model hands it on at every init.
struct SinteringPairLaw {
  const SinteringPropertyTable* table = nullptr;
  sinter::LawOptions lawOptions;
  int neckOffset = -1;  // contact history offset of the stored neck a_max^2
  int frozenOffset = -1;  // offset of the overlap a cold contact is about
};

// An integrator that can make a contact stable within its step: the explicit
// guard of the normal model (sintering_contact_checks.h) hands it the
// contacts whose eta dt / m_eff exceeds limit() instead of stopping the run,
// and the integrator raises the masses before it uses the forces (the
// explicit scheme raises the two particles' scaled masses; docs/sweep.md,
// "The stability guard").
class StabilityResponder {
 public:
  virtual ~StabilityResponder() {}
  // the largest eta dt / m_eff the integrator keeps (below 2, the limit)
  virtual double limit() const = 0;
  // contact of local atom i with atom j (a ghost, or -1 for a wall) needs
  // m_eff raised by factor (> 1); false: the integrator does not act now
  // (then the guard proceeds as without it)
  virtual bool raiseMasses(int i, int j, double factor) = 0;
};

// One per pair-style normal model (walls have none).
class SinteringIntegratorExtension {
 public:
  virtual ~SinteringIntegratorExtension() {}
  // Registers the integrator's pair-style keywords; the targets must be
  // members of the extension (LIGGGHTS' Settings keep pointers to them).
  virtual void registerSettings(Settings& settings) = 0;
  // After `pair_style` parsed the keywords.
  virtual void afterSettings() = 0;
  // At every init of the pair style (inside force->init(), before modify->init()).
  virtual void connect(const SinteringPairLaw& law) = 0;
  // After connect(): whether this integrator moves the particles in the coming
  // run (then the explicit stability guard of the normal model is off).
  virtual bool integratesParticles() const { return false; }
  // After connect(): the integrator's response to an unstable contact, or
  // none (the guard then stops the run or warns).
  virtual StabilityResponder* stabilityResponder() { return nullptr; }
};

typedef std::unique_ptr<SinteringIntegratorExtension> (*SinteringIntegratorFactory)(
    LAMMPS_NS::LAMMPS* lmp);

// The factories registered in this library (constructed on first use, so
// registration from any static initialiser is safe).
inline std::vector<SinteringIntegratorFactory>& sinteringIntegratorFactories() {
  static std::vector<SinteringIntegratorFactory> factories;
  return factories;
}

// For a static initialiser of an integrator: `const bool registered =
// registerSinteringIntegrator(&create);`
inline bool registerSinteringIntegrator(SinteringIntegratorFactory factory) {
  sinteringIntegratorFactories().push_back(factory);
  return true;
}

// The extensions of one normal model, one per registered factory.
inline std::vector<std::unique_ptr<SinteringIntegratorExtension>> createSinteringIntegrators(
    LAMMPS_NS::LAMMPS* lmp) {
  std::vector<std::unique_ptr<SinteringIntegratorExtension>> out;
  for (SinteringIntegratorFactory factory : sinteringIntegratorFactories())
    out.push_back(factory(lmp));
  return out;
}

}  // namespace Sintering
}  // namespace LIGGGHTS
