// The whole contact law applied to two spheres in 3D: normal plus tangential
// force and the torques. The LIGGGHTS adapters call the scalar functions of
// sintering_law.h directly on the data LIGGGHTS already computed; this vector
// form composes the same functions and is what the unit tests (and solvers
// that need the forces outside a LIGGGHTS pair loop) use.
#pragma once

#include <Eigen/Dense>

#include "sintering_law.h"

namespace sinter {

struct Sphere {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct PairForces {
  bool inContact = false;
  Eigen::Vector3d forceOnI = Eigen::Vector3d::Zero();  // j gets -forceOnI
  Eigen::Vector3d torqueOnI = Eigen::Vector3d::Zero();
  Eigen::Vector3d torqueOnJ = Eigen::Vector3d::Zero();
  NormalContact normal;
};

// rotation == false is the MUSEN law: v_t is the translational relative
// velocity only and the tangential force exerts no torque. rotation == true
// uses the relative velocity of the two surfaces at the contact point
// (including omega x r) and applies the matching torques, so that the
// tangential dashpot also damps rolling-free spin about the contact.
inline PairForces pairForces(const Sphere& i, const Sphere& j,
                             const PairLaw& law, double storedNeckRadiusSq,
                             const LawOptions& options, bool rotation) {
  PairForces out;
  const Eigen::Vector3d d = j.x - i.x;
  const double dist = d.norm();
  const double overlap = i.radius + j.radius - dist;
  // no contact, or coincident centres (no normal defined): no force
  if (!(overlap > 0.0) || !(dist > 0.0)) return out;
  out.inContact = true;

  const Eigen::Vector3d n = d / dist;  // from i towards j
  const double rStar = effectiveRadius(i.radius, j.radius);
  Eigen::Vector3d vRel = i.v - j.v;
  const double vn = vRel.dot(n);
  out.normal = evaluateNormal(law, rStar, overlap, vn, storedNeckRadiusSq, options);

  // lever arms from each centre to the contact plane (LIGGGHTS convention)
  const double ci = i.radius - 0.5 * overlap;
  const double cj = j.radius - 0.5 * overlap;
  if (rotation) vRel += ci * i.omega.cross(n) + cj * j.omega.cross(n);
  const Eigen::Vector3d vt = vRel - vRel.dot(n) * n;
  const Eigen::Vector3d ft = -out.normal.tangentialViscosity * vt;

  out.forceOnI = out.normal.forceAlongN * n + ft;
  if (rotation) {
    out.torqueOnI = ci * n.cross(ft);
    out.torqueOnJ = cj * n.cross(ft);
  }
  return out;
}

}  // namespace sinter
