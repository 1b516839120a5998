// The explicit scheme's pair-style keywords (docs/sweep.md, "Time
// integration"; doc/fix_sinter_explicit.md) and their checks. Pure C++.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace sinter {
namespace explicit_scheme {

struct ExplicitOptions {
  bool enabled = false;          // explicitScheme on|off
  double eps = 1e-3;             // explicitEps: dt = eps t
  double stability = 0.5;        // explicitStability: f of the mass scaling
  double segmentSteps = 50;      // explicitSegmentSteps: steps between two mass scalings
  double boxGain = 1.0;          // explicitBoxGain: kappa of the box controller
  double massContrast = 0.0;     // explicitMassContrast: lightest / heaviest scaled mass
                                 // (0: none; the stability guard acts instead)
  double rateExponent = 2.0 / 3.0;  // explicitRateExponent: feed-forward c ~ t^-exponent

  // visits (keyword, member, default) for the registration as pair keywords
  template <class Visitor>
  void visitWith(const ExplicitOptions& d, Visitor&& v) {
    v("explicitScheme", enabled, d.enabled);
    v("explicitEps", eps, d.eps);
    v("explicitStability", stability, d.stability);
    v("explicitSegmentSteps", segmentSteps, d.segmentSteps);
    v("explicitBoxGain", boxGain, d.boxGain);
    v("explicitMassContrast", massContrast, d.massContrast);
    v("explicitRateExponent", rateExponent, d.rateExponent);
  }

  int segment() const { return static_cast<int>(segmentSteps); }

  // "" if the options are usable, else what is wrong (naming the keyword)
  std::string violation() const {
    std::ostringstream s;
    if (!(eps > 0.0 && eps <= 0.1))
      s << "explicitEps must be in (0, 0.1] (dt = eps t), got " << eps;
    else if (!(stability > 0.0 && stability <= 1.0))
      s << "explicitStability must be in (0, 1], got " << stability;
    else if (!(segmentSteps >= 2.0 && segmentSteps <= 1e6 &&
               segmentSteps == std::floor(segmentSteps)))
      s << "explicitSegmentSteps must be a whole number of steps in [2, 1e6], got "
        << segmentSteps;
    else if (!(boxGain > 0.0 && boxGain <= 1.0))
      s << "explicitBoxGain must be in (0, 1], got " << boxGain;
    else if (!(massContrast >= 0.0 && massContrast <= 1.0))
      s << "explicitMassContrast must be in [0, 1], got " << massContrast;
    else if (!(rateExponent >= 0.0 && rateExponent <= 2.0))
      s << "explicitRateExponent must be in [0, 2], got " << rateExponent;
    return s.str();
  }
};

}  // namespace explicit_scheme
}  // namespace sinter
