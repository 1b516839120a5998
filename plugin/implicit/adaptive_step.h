// Adaptive time step of the implicit integrator: the next step is the
// largest one for which no contact's overlap changes by more than a fraction
// c of itself,
//     dt <= c * max(xi, f * 2 R*) / |d xi / dt|       for every contact,
// no sphere moves more than a fraction d of the neighbour skin,
//     dt <= d * skin / |v|,
// and the step grows by at most a factor g per step, within optional
// bounds [dt_min, dt_max]. The floor f * 2 R* keeps a contact that has just
// formed (xi -> 0) from stalling the run. The neck grows as t^(1/6) and the
// approach as t^(1/3), so the step grows about linearly with time.
// Pure C++; the LIGGGHTS fix feeds it the contacts and reduces the limit over
// the ranks (MPI_MIN) before nextTimestep().
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "implicit_options.h"

namespace sinter {
namespace implicit {

class StepLimiter {
 public:
  void clear() { limit_ = std::numeric_limits<double>::infinity(); }

  // overlap xi [m] (at the new positions), 2 R* [m], overlap rate [m/s]
  void contact(double overlap, double twoRStar, double rate, const ImplicitOptions& o) {
    const double speed = std::fabs(rate);
    if (!(speed > 0.0)) return;
    const double ref = std::max(overlap, o.overlapFloor * twoRStar);
    if (!(ref > 0.0)) return;
    limit_ = std::min(limit_, o.maxOverlapChange * ref / speed);
  }

  // speed |v| [m/s] of one sphere, neighbour skin [m]
  void displacement(double speed, double skin, const ImplicitOptions& o) {
    if (!(speed > 0.0) || !(skin > 0.0)) return;
    limit_ = std::min(limit_, o.maxDisplacement * skin / speed);
  }

  double limit() const { return limit_; }
  double& limitRef() { return limit_; }

 private:
  double limit_ = std::numeric_limits<double>::infinity();
};

// The next step from the (globally reduced) limit and the step just taken.
inline double nextTimestep(double dtOld, double limit, const ImplicitOptions& o) {
  double dt = std::min(limit, o.maxGrowth * dtOld);
  if (o.maxTimestep > 0.0) dt = std::min(dt, o.maxTimestep);
  if (o.minTimestep > 0.0) dt = std::max(dt, o.minTimestep);
  return dt;
}

}  // namespace implicit
}  // namespace sinter
