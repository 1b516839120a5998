#include "sintering_implicit_hook.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "memory.h"
#include "modify.h"

#include "fix_sinter_implicit.h"

using namespace LAMMPS_NS;

namespace LIGGGHTS {
namespace Sintering {

namespace {

// Modify keeps the global fix state of a restart file in protected members
// until the first init; a fix created through add_fix() gets it passed in,
// but ours is not created that way. Pointers to the members, formed through
// a derived class (which is what C++ allows for protected members), read it
// without touching Modify's layout. The class is never instantiated.
struct ModifyRestartAccess : Modify {
  static char** Modify::*ids() { return &ModifyRestartAccess::id_restart_global; }
  static char** Modify::*styles() { return &ModifyRestartAccess::style_restart_global; }
  static char** Modify::*states() { return &ModifyRestartAccess::state_restart_global; }
};

// The restart file's state of fix `implicit`, if there is one (every rank).
bool restartState(LAMMPS* lmp, const double*& data, int& n) {
  Modify* modify = lmp->modify;
  char** ids = modify->*ModifyRestartAccess::ids();
  char** styles = modify->*ModifyRestartAccess::styles();
  char** states = modify->*ModifyRestartAccess::states();
  for (int i = 0; i < modify->nfix_restart_global; ++i) {
    if (std::strcmp(ids[i], FixSinterImplicit::kId) == 0 &&
        std::strcmp(styles[i], FixSinterImplicit::kStyle) == 0) {
      data = reinterpret_cast<const double*>(states[i]);
      // a fixed-size array of doubles (FixSinterImplicit::write_restart)
      n = FixSinterImplicit::kStateSize;
      return true;
    }
  }
  return false;
}

[[noreturn]] void fail(LAMMPS* lmp, const std::string& message) {
  lmp->error->all(FLERR, ("pair gran model sintering implicit: " + message).c_str());
  std::abort();
}

FixSinterImplicit* findFix(LAMMPS* lmp) {
  const int ifix = lmp->modify->find_fix(FixSinterImplicit::kId);
  if (ifix < 0) return nullptr;
  Fix* f = lmp->modify->fix[ifix];
  if (std::strcmp(f->style, FixSinterImplicit::kStyle) != 0)
    fail(lmp, std::string("the fix ID '") + FixSinterImplicit::kId + "' is taken by a fix of style " +
                  f->style + "; rename that fix");
  return static_cast<FixSinterImplicit*>(f);
}

// Appends a new fix to Modify's list, as Modify::add_fix() would.
FixSinterImplicit* createFix(LAMMPS* lmp) {
  char id[] = "implicit";
  char group[] = "all";
  char style[] = "sinter/implicit";
  char* args[3] = {id, group, style};
  FixSinterImplicit* fix = new FixSinterImplicit(lmp, 3, args);
  Modify* modify = lmp->modify;
  if (modify->nfix == modify->maxfix) {
    modify->maxfix += 4;
    modify->fix = static_cast<Fix**>(
        lmp->memory->srealloc(modify->fix, modify->maxfix * sizeof(Fix*), "modify:fix"));
    lmp->memory->grow(modify->fmask, modify->maxfix, "modify:fmask");
  }
  modify->fix[modify->nfix] = fix;
  modify->fmask[modify->nfix] = fix->setmask();
  modify->nfix++;
  return fix;
}

}  // namespace

void implicitAfterSettings(LAMMPS* lmp, const ImplicitHookState& s) {
  FixSinterImplicit* fix = findFix(lmp);
  if (!s.options.enabled) {
    if (fix) lmp->modify->delete_fix(FixSinterImplicit::kId);
    return;
  }
  const std::string why = s.options.violation();
  if (!why.empty()) fail(lmp, why);
  if (!fix) fix = createFix(lmp);
  fix->configure(s.options);
}

void implicitConnect(LAMMPS* lmp, ImplicitHookState& s, const SinteringPropertyTable* table,
                     const sinter::LawOptions& lawOptions, int neckOffset) {
  const double* state = nullptr;
  int n = 0;
  const bool haveState = restartState(lmp, state, n);
  if (haveState && !s.settingsParsed) {
    // read_restart rebuilt the pair style from its hash code without its
    // keywords: take the integrator's options from the restart file
    sinter::implicit::ImplicitOptions restored;
    if (FixSinterImplicit::stateOptions(state, n, restored)) s.options = restored;
  }
  implicitAfterSettings(lmp, s);
  if (!s.options.enabled) return;
  FixSinterImplicit* fix = findFix(lmp);
  fix->attach(table, lawOptions, s.rotation, neckOffset);
  if (haveState) fix->restoreState(state, n);
}

}  // namespace Sintering
}  // namespace LIGGGHTS
