/* How the explicit scheme enters a LIGGGHTS run (docs/sweep.md, "The
   explicit scheme in process"; doc/fix_sinter_explicit.md).

   As for the implicit integrator (plugin/implicit/implicit_extension.cpp):
   LIGGGHTS 3.8 has compile-time fix tables, so the scheme registers an
   extension of the sintering normal model
   (plugin/liggghts/sintering_integrator_extension.h):
   - its pair-style keywords (`explicitScheme on`, `explicitEps 1e-3`, ...)
     are registered with LIGGGHTS' Settings;
   - afterSettings() creates the fix (ID `explicit`, style `sinter/explicit`)
     and appends it to Modify's fix list; `explicitScheme off` removes it;
   - connect() hands it the law of the pair style at every init and, at the
     first init after read_restart, its state from the restart file (Modify
     hands a restart state only to the fixes it creates itself).
   It reports integratesParticles() false: the scheme's masses are the ones
   the pair style's explicit stability guard checks (rmass = S_i m_i), as
   with fix nve/sphere and the sweep driver's mass scaling. Its fix is the
   guard's StabilityResponder: a contact past the scheme's stable margin
   raises the masses of its particles instead of stopping the run. */
#include "fix_insert_stream.h"  // must precede pair_gran.h users (incomplete public header)

#include <cstring>
#include <memory>
#include <string>

#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "modify.h"
#include "settings.h"

#include "explicit_options.h"
#include "fix_sinter_explicit.h"
#include "modify_access.h"
#include "sintering_error.h"
#include "integrator_fix_support.h"
#include "sintering_integrator_extension.h"

using namespace LAMMPS_NS;

namespace LIGGGHTS {
namespace Sintering {

namespace {

const char* const kCaller = "pair gran model sintering explicitScheme: ";

[[noreturn]] void fail(LAMMPS* lmp, const std::string& message) {
  failAll(lmp, kCaller + message);
}

FixSinterExplicit* findFix(LAMMPS* lmp) {
  return findIntegratorFix<FixSinterExplicit>(lmp, kCaller);
}

FixSinterExplicit* createFix(LAMMPS* lmp) { return createIntegratorFix<FixSinterExplicit>(lmp); }

class ExplicitSchemeExtension : public SinteringIntegratorExtension {
 public:
  explicit ExplicitSchemeExtension(LAMMPS* lmp) : lmp_(lmp) {}

  void registerSettings(Settings& settings) override {
    options_.visitWith(sinter::explicit_scheme::ExplicitOptions(), SettingsKeywords{settings});
  }

  void afterSettings() override {
    FixSinterExplicit* fix = findFix(lmp_);
    if (!options_.enabled) {
      if (fix) lmp_->modify->delete_fix(FixSinterExplicit::kId);
      return;
    }
    const std::string why = options_.violation();
    if (!why.empty()) fail(lmp_, why);
    const bool created = !fix;
    if (created) fix = createFix(lmp_);
    fix->configure(options_);
    // a fix created after read_restart takes the file's state at once, so
    // that the time step and the scheme's state are in place before the
    // next run's init, as in the run that wrote the file
    const char* state = restartStateOf(lmp_, FixSinterExplicit::kId, FixSinterExplicit::kStyle);
    if (created && state) fix->restoreState(state);
  }

  void connect(const SinteringPairLaw& law) override {
    const char* state =
        restartStateOf(lmp_, FixSinterExplicit::kId, FixSinterExplicit::kStyle);
    if (!options_.enabled) {
      // read_restart rebuilds the pair style without its keywords
      if (state && lmp_->comm->me == 0)
        lmp_->error->warning(FLERR, "pair gran model sintering explicitScheme: the restart file "
                                    "holds the state of fix explicit, but explicitScheme is off; "
                                    "to continue the scheme repeat the pair_style line with "
                                    "'explicitScheme on' after read_restart");
      return;
    }
    FixSinterExplicit* fix = findFix(lmp_);
    if (!fix) {
      afterSettings();
      fix = findFix(lmp_);
    }
    fix->attach(law);
  }

  StabilityResponder* stabilityResponder() override {
    return options_.enabled ? findFix(lmp_) : nullptr;
  }

 private:
  LAMMPS* lmp_;
  sinter::explicit_scheme::ExplicitOptions options_;
};

std::unique_ptr<SinteringIntegratorExtension> createExplicitExtension(LAMMPS* lmp) {
  return std::unique_ptr<SinteringIntegratorExtension>(new ExplicitSchemeExtension(lmp));
}

const bool registered = registerSinteringIntegrator(&createExplicitExtension);

}  // namespace

}  // namespace Sintering
}  // namespace LIGGGHTS
