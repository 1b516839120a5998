/* How the implicit integrator enters a LIGGGHTS run (docs/implicit.md).

   LIGGGHTS 3.8 has compile-time fix tables, so a plugin cannot add a fix
   style. Instead the sintering normal model, which every route loads (the
   LD_PRELOAD library, the liggghts-sinter launcher and a source-tree build
   alike), owns the integrator:

   - its pair-style keywords (`implicit on`, `implicitTolerance 1e-8`, ...)
     are registered here with LIGGGHTS' Settings;
   - when `pair_style` parses them, implicitAfterSettings() creates the fix
     (ID `implicit`, style `sinter/implicit`) and appends it to Modify's
     public fix list, so that `thermo_style ... f_implicit[1]` finds it;
     `implicit off` removes it again;
   - at every init (each `run`), implicitConnect() hands the fix the law of
     the pair style (property table, neck memory, rotation, history offset)
     and restores its state from a restart file. force->init() runs before
     modify->init(), which then puts the fix into its final_integrate list.

   Only this header is included by normal_model_sintering.h. */
#pragma once

#include "settings.h"

#include "implicit_options.h"
#include "sintering_law.h"

namespace LAMMPS_NS {
class LAMMPS;
}

namespace LIGGGHTS {
namespace Sintering {

class SinteringPropertyTable;

struct ImplicitHookState {
  sinter::implicit::ImplicitOptions options;
  bool rotation = false;        // mirrors the tangential model's tangentialRotation
  bool settingsParsed = false;  // false if the model was rebuilt from a restart file
};

inline void registerImplicitSettings(Settings& settings, ImplicitHookState& s) {
  sinter::implicit::ImplicitOptions& o = s.options;
  const sinter::implicit::ImplicitOptions d;
  settings.registerOnOff("implicit", o.enabled, d.enabled);
  settings.registerDoubleSetting("implicitTolerance", o.tolerance, d.tolerance);
  settings.registerDoubleSetting("implicitMaxIterations", o.maxIterations, d.maxIterations);
  settings.registerDoubleSetting("implicitPreconditioner", o.preconditioner, d.preconditioner);
  settings.registerOnOff("implicitStrict", o.strict, d.strict);
  settings.registerOnOff("implicitAdaptive", o.adaptive, d.adaptive);
  settings.registerDoubleSetting("implicitMaxOverlapChange", o.maxOverlapChange, d.maxOverlapChange);
  settings.registerDoubleSetting("implicitOverlapFloor", o.overlapFloor, d.overlapFloor);
  settings.registerDoubleSetting("implicitMaxGrowth", o.maxGrowth, d.maxGrowth);
  settings.registerDoubleSetting("implicitMinTimestep", o.minTimestep, d.minTimestep);
  settings.registerDoubleSetting("implicitMaxTimestep", o.maxTimestep, d.maxTimestep);
  settings.registerDoubleSetting("implicitMaxDisplacement", o.maxDisplacement, d.maxDisplacement);
  settings.registerOnOff("implicitClusterInertia", o.clusterInertia, d.clusterInertia);
  // the same setting object as the tangential model's keyword (LIGGGHTS'
  // Settings propagate one value to every registered target)
  settings.registerOnOff("tangentialRotation", s.rotation, false);
  s.settingsParsed = true;
}

// After `pair_style` parsed the keywords: create, reconfigure or delete the fix.
void implicitAfterSettings(LAMMPS_NS::LAMMPS* lmp, const ImplicitHookState& s);

// At every init of the pair style (not for walls).
void implicitConnect(LAMMPS_NS::LAMMPS* lmp, ImplicitHookState& s,
                     const SinteringPropertyTable* table, const sinter::LawOptions& lawOptions,
                     int neckOffset);

}  // namespace Sintering
}  // namespace LIGGGHTS
