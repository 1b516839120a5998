/* The sweep's explicit scheme inside LIGGGHTS (docs/sweep.md, "Time
   integration" and "The explicit scheme in process").

   A LIGGGHTS Fix that replaces fix nve/sphere and the sweep driver's
   per-segment work. Every `explicitSegmentSteps` steps (a segment) it
     - sets dt = eps t (t: the physical time at the segment start),
     - sets the per-particle mass scaling S_i (mass_scaling.h) from the
       contacts' viscosities and cap stiffnesses predicted for the end of the
       segment (explicit_mechanics.h), scaling rmass and density alike (the
       true volume m_i / rho_i, from which massConservation grows the radius,
       stays), keeping each particle's momentum when S_i grows,
     - updates the compaction rate of the periodic box for zero mean stress
       (box_controller.h) from the virial pressure of the segment's second
       half, and gives the change of rate to the particles as an affine
       velocity field;
   and every step it integrates velocity Verlet as fix nve/sphere and shrinks
   the box by itself as `fix deform ... trate ... remap v` does (the box
   velocity h_rate is set from the first step of every run on, so fix
   deform's zeroed h_rate on the first step of a run does not arise). At the
   end of a segment it stops (holds: no motion for the rest of the `run`) at a
   density (fix_modify explicit stopDensity), at an end time (endTime) or when
   sintering has ended (every neck past its cap).

   Between two plans, a contact that the plan did not foresee (a young neck
   that stiffens faster than predicted, a light particle that meets a slow
   one) can exceed the stable eta dt / m_eff = 2 f. The pair style's guard
   then hands it to the fix (a StabilityResponder), which raises the scaled
   masses of its two particles by the missing factor, keeping their momenta,
   before the step's second half kick (docs/sweep.md, "The stability
   guard"). So no mass has to be kept heavy in advance for such contacts.

   Like the implicit integrator, the fix is created by the sintering normal
   model (`pair_style gran model sintering ... explicitScheme on`, ID
   `explicit`, style `sinter/explicit`; explicit_extension.cpp); thermo
   f_explicit[k] are listed in doc/fix_sinter_explicit.md. */
#pragma once

#include <vector>

#include "fix.h"

#include "box_controller.h"
#include "explicit_options.h"
#include "sintering_integrator_extension.h"

namespace LAMMPS_NS {
class PairGran;
class Compute;
}  // namespace LAMMPS_NS

namespace LIGGGHTS {
namespace Sintering {

class FixSinterExplicit : public LAMMPS_NS::Fix, public StabilityResponder {
 public:
  static const char* const kId;     // "explicit"
  static const char* const kStyle;  // "sinter/explicit"
  enum { kVectorSize = 15 };
  // f_explicit[10]: why the scheme stopped
  enum Stop { kRunning = 0, kDensity = 1, kEndTime = 2, kSinteringEnded = 3 };

  FixSinterExplicit(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~FixSinterExplicit();

  int setmask();
  void init();
  void setup(int);
  void initial_integrate(int);
  void final_integrate();
  void end_of_step();
  void post_run();
  void reset_dt() {}
  double compute_vector(int);
  int modify_param(int, char**);
  double memory_usage();

  // per-atom S_i, carried with the atoms
  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double*);
  int unpack_exchange(int, double*);
  // the scaled masses and densities of the ghosts (the pair style's m_eff)
  int pack_comm(int, int*, double*, int, int*);
  void unpack_comm(int, int, double*);

  // StabilityResponder: eta dt / m_eff kept at most 2 f (f: explicitStability)
  double limit() const override { return 2.0 * options_.stability; }
  bool raiseMasses(int i, int j, double factor) override;

  void configure(const sinter::explicit_scheme::ExplicitOptions& options);
  void attach(const SinteringPairLaw& law);

  // The scheme's state across write_restart/read_restart (global restart
  // state: schedule, time, dt, segment counters, box controller, stop, and
  // S_i of every atom by tag; rmass and density, already scaled, are in the
  // atom data). A model-created fix is not handed its state by Modify:
  // the extension calls restoreState() at the first init after read_restart.
  void write_restart(FILE* fp);
  void restoreState(const char* raw);

 private:
  void halfKick();  // v and omega by dt/2 with the scaled masses
  void applyRaises();  // the masses the guard asked for in this step's forces
  [[noreturn]] void fail(const std::string& what);
  void planSegment(double pressure);
  int addComputes();
  void setTimestep(double dt);
  void applyBoxRate();
  double massDensity() const;
  double lensDensity() const;
  double currentPressure();

  sinter::explicit_scheme::ExplicitOptions options_;
  SinteringPairLaw law_;
  bool attached_ = false;
  LAMMPS_NS::PairGran* pair_ = nullptr;
  LAMMPS_NS::Compute* pressure_ = nullptr;

  double* scaling_ = nullptr;  // S_i per atom (1 until the first segment)

  // fix_modify: the schedule
  double startTime_ = -1.0;  // t0 [s] (< 0: not set; the fix does nothing)
  double endTime_ = 0.0;     // 0: none
  double stopDensity_ = 0.0;  // 0: none
  bool stopOnLens_ = false;  // stopDensity measure: lens-corrected (else true volume)

  // state
  bool started_ = false;
  double time_ = 0.0;         // physical time t [s]
  double dt_ = 0.0;
  int stepInSegment_ = 0;
  long segments_ = 0;
  int stop_ = kRunning;
  double pressureSum_ = 0.0;
  int pressureSamples_ = 0;
  double pressureAvg_ = 0.0;
  double sigma_ = 0.0, sigma0_ = -1.0, viscousBound_ = 0.0;
  double sMin_ = 0.0, sMedian_ = 0.0, sMax_ = 0.0;
  double rhoLens_ = 0.0;
  sinter::explicit_scheme::BoxController box_;
  // the guard's requests of this step: factor per local atom (1: none) and
  // the atoms asked for; raisedTotal_: particles raised since the fix was
  // created (all ranks; f_explicit[15])
  std::vector<double> raise_;
  std::vector<int> raised_;
  double raisedTotal_ = 0.0;
  double raisedAtRunStart_ = 0.0;
};

}  // namespace Sintering
}  // namespace LIGGGHTS
