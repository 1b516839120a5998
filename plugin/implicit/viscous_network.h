// The linear system of one implicit step, matrix-free:
//
//     A = M/dt + C,     C = sum over contacts of the contact's viscous block
//
// Every contact couples the velocities of its two spheres exactly as the
// sintering law's dashpots do (docs/model.md §2), through the contact kernel
// (plugin/core/sintering_contact.h): with the unit normal n from i to j and
// the relative velocity at the contact
//     w   = (v_i - v_j)                                       (translation only)
//     w   = (v_i - v_j) + (c_i omega_i + c_j omega_j) x n    (tangentialRotation on)
// the force on i is  -eta_n (w.n) n - eta_t (w - (w.n) n),  j gets the
// opposite, and with rotation the torques are c_i n x F_t on i and c_j n x F_t
// on j (F_t the tangential force on i). A p is the negative of that
// generalised force for velocities p, so A is symmetric positive definite
// (M > 0, C positive semi-definite). eta_n may include dt times an elastic
// stiffness (a neck beyond the end of sintering), which makes the elastic
// force implicit in the position as well, and springT the turn of an
// attractive normal force across n (geometricStiffness below); the
// right-hand side takes both at v_k (subtractSpringTerms). springT resists
// a rigid rotation of the pair (translation only), as the tangential dashpot
// does without rotation. With rotation A also holds the neck's resistance
// to the relative rotation of the two spheres (setNeckRotationResistance
// below), which is no force of the law.
//
// Degrees of freedom per sphere: 3 (translation) or 6 (translation, then
// rotation). The rotational unknown of sphere i is r_i omega_i, a velocity
// like the translational ones: the symmetric diagonal scaling D A D with
// D = diag(1, 1/r) of the system in omega. In omega the spin block (I/dt =
// 0.4 m r^2/dt, lever arms c ~ r) is r^2 ~ 1e-12 m^2 smaller than the
// translation block, beyond what the block factorisation and the conjugate
// gradient resolve in double precision; in r omega both are ~ m/dt and
// eta. The lever arms of a ViscousContact are therefore c/r, the spin
// moment 0.4 m/dt, the spin right-hand side torque/r.
// Spheres are numbered 0..nOwned-1 (rows of this rank) followed by ghost
// copies; a contact adds its reaction row for j only if j is owned.
// Pure C++: no LIGGGHTS, no MPI.
#pragma once

#include <cstddef>
#include <vector>

#include "sintering_contact.h"
#include "sintering_geometry.h"

namespace sinter {
namespace implicit {

struct ViscousContact {
  int i = 0;            // owned sphere
  int j = 0;            // owned or ghost sphere
  bool jOwned = true;   // add the row of j (false for ghosts: their owner does)
  double n[3] = {0.0, 0.0, 1.0};  // unit normal from i to j
  double etaN = 0.0;    // normal coefficient [N s/m]
  double etaT = 0.0;    // tangential viscosity [N s/m]
  double ci = 0.0;      // lever arm from centre i to the contact plane / r_i
  double cj = 0.0;      // lever arm from centre j to the contact plane / r_j
  // resistance of the neck to the relative rotation of the two spheres (see
  // neckRotationResistance below), only in the operator [N m s]
  double kRoll = 0.0;   // about an axis in the contact plane
  double kTwist = 0.0;  // about n
  double invRi = 0.0;   // 1 / r_i (the spin unknown is r omega)
  double invRj = 0.0;   // 1 / r_j
  // the part of etaN that is a spring made implicit in the position, dt k
  // (a neck beyond the end of sintering, a cold contact) [N s/m]
  double springN = 0.0;
  // dt F/d: the turn of an attractive normal force F with the line of
  // centres (length d), implicit in the position (geometricStiffness below)
  // [N s/m]; it acts on the relative translation across n, without lever arms
  double springT = 0.0;
};

// What the assembly keeps of each contact besides its operator block: the
// step control and the diagnostics need it.
struct ContactRecord {
  double radsum = 0.0;       // r_i + r_j
  double twoRStar = 0.0;     // 2 R*
  double overlap = 0.0;      // at the positions of the solve
  double etaNViscous = 0.0;  // eta_n alone (without dt k)
  double kElastic = 0.0;     // stiffness of a capped neck, 0 while sintering
};

// The contact between owned sphere i and sphere j of radii ri, rj with the
// given geometry and viscosities (eta_n possibly including dt k, see above).
inline ViscousContact viscousContact(int i, int j, bool jOwned, const ContactGeometry& g,
                                     double etaN, double etaT, double ri, double rj) {
  ViscousContact c;
  c.i = i;
  c.j = j;
  c.jOwned = jOwned;
  for (int k = 0; k < 3; ++k) c.n[k] = g.n[k];
  c.etaN = etaN;
  c.etaT = etaT;
  c.ci = g.leverI / ri;
  c.cj = g.leverJ / rj;
  return c;
}

// springT of a contact whose normal force on i is F along n (> 0:
// attractive; the dashpot at v_k included) at centre distance d, for the
// step dt. The force turns with the line of centres: a relative
// displacement u of the centres across n changes the force on i by
// (F/d) u, a stiffness F/d that the forces of the start of the step leave
// explicit. In the sweep's late stage a sintering neck next to capped ones
// carries F ~ 1e-6 N at d ~ 1e-6 m against tangential dashpots of ~0.2
// N s/m: explicit, the step is unstable (period two) beyond dt ~ 2 eta / (F/d),
// about 1 s, and the overlap bound held the step there (docs/implicit.md,
// "The scheme"). Implicit as dt F/d, like the springs. A repulsive force
// (F < 0) gives a negative stiffness; it stays explicit, so that A stays
// positive definite (explicit, a negative stiffness grows monotonically at
// its physical rate instead of oscillating).
inline double geometricStiffness(double force, double distance, double dt) {
  return force > 0.0 && distance > 0.0 ? dt * force / distance : 0.0;
}

// The neck of radius a resists a rotation of sphere i relative to sphere j,
// which the point-contact law of the pair style does not see (its dashpots
// act on the velocity at the contact point only): the law's grain-boundary
// diffusion (eta_n = pi a^4 / (8 Delta), docs/model.md §2) with a normal
// velocity that varies linearly across the neck gives the bending moment
// eta_n a^2 / 12 per unit relative angular velocity, and the tangential
// dashpot spread evenly over the neck the twisting moment eta_t a^2 / 2.
// Without them the rolling and twisting of every contact is held only by
// the spin inertia (~1e-9 of the viscous terms), and the conjugate gradient
// stalls (docs/implicit.md, "Rotation and failed solves"). They enter the operator only, not
// the forces: they resist the change of the relative spin within a step and
// leave the overdamped state, the forces and the torques those of the law.
inline void setNeckRotationResistance(ViscousContact& c, double neckRadiusSq, double ri,
                                      double rj) {
  c.kRoll = c.etaN * neckRadiusSq / 12.0;
  c.kTwist = c.etaT * neckRadiusSq / 2.0;
  c.invRi = 1.0 / ri;
  c.invRj = 1.0 / rj;
}

// y_i += R_c p and (if yj) y_j += R_c p, R_c the neck's resistance to the
// relative rotation (above) in the spin unknowns r omega: the relative
// angular velocity is p_i/r_i - p_j/r_j, the moment on i is minus the
// resistance times it, on j the opposite; the rows are moment / r.
inline void applyNeckRotation(const ViscousContact& c, const double* si, const double* sj,
                              double* yi, double* yj) {
  double w[3];
  for (int k = 0; k < 3; ++k) w[k] = si[k] * c.invRi - sj[k] * c.invRj;
  const double wn = dot3(w, c.n);
  double m[3];
  for (int k = 0; k < 3; ++k) m[k] = c.kRoll * (w[k] - wn * c.n[k]) + c.kTwist * wn * c.n[k];
  for (int k = 0; k < 3; ++k) yi[k] += m[k] * c.invRi;
  if (yj)
    for (int k = 0; k < 3; ++k) yj[k] -= m[k] * c.invRj;
}

// y_i += A_c p and (if yj) y_j += A_c p for one contact; pi, pj are the
// velocity blocks of the two spheres (ndof entries each). A_c p is minus the
// dashpot force and torques of the contact kernel for the velocities p.
inline void applyContact(const ViscousContact& c, int ndof, const double* pi,
                         const double* pj, double* yi, double* yj) {
  double vt[3];
  const double vn = relativeVelocity(pi, pj, c.n, vt);
  double across[3];  // the translation part of vt, for springT
  for (int k = 0; k < 3; ++k) across[k] = vt[k];
  if (ndof == 6) addSpinVelocity(pi + 3, pj + 3, c.n, c.ci, c.cj, vt);
  double ft[3], f[3];
  tangentialDashpot(c.etaT, vt, ft);
  dashpotForce(c.etaN, vn, c.n, ft, f);
  for (int k = 0; k < 3; ++k) f[k] -= c.springT * across[k];
  for (int k = 0; k < 3; ++k) yi[k] -= f[k];
  if (yj)
    for (int k = 0; k < 3; ++k) yj[k] += f[k];
  if (ndof == 6) {
    double t[3];
    leverTorque(c.ci, c.n, ft, t);
    for (int k = 0; k < 3; ++k) yi[3 + k] -= t[k];
    if (yj) {
      leverTorque(c.cj, c.n, ft, t);
      for (int k = 0; k < 3; ++k) yj[3 + k] -= t[k];
    }
    applyNeckRotation(c, pi + 3, pj + 3, yi + 3, yj ? yj + 3 : nullptr);
  }
}

class ViscousNetwork {
 public:
  // nOwned rows, nTotal spheres addressable (owned + ghosts), ndof 3 or 6.
  void reset(int nOwned, int nTotal, int ndof) {
    nOwned_ = nOwned;
    nTotal_ = nTotal;
    ndof_ = ndof;
    inertia_.assign(static_cast<std::size_t>(nOwned) * ndof, 0.0);
    contacts_.clear();
  }
  // M/dt of an owned sphere: mass/dt for translation, moment of inertia of
  // the spin unknown r omega (I/r^2)/dt for rotation.
  void setInertia(int k, double massOverDt, double momentOverDt) {
    double* d = &inertia_[static_cast<std::size_t>(k) * ndof_];
    for (int a = 0; a < 3; ++a) d[a] = massOverDt;
    for (int a = 3; a < ndof_; ++a) d[a] = momentOverDt;
  }
  void addContact(const ViscousContact& c) { contacts_.push_back(c); }
  // eta_n of contact k (the exact-impulse step, neck_impulse.h, changes it
  // between its solves)
  void setNormalCoefficient(std::size_t k, double etaN) { contacts_[k].etaN = etaN; }
  void setTangentialViscosity(std::size_t k, double etaT) { contacts_[k].etaT = etaT; }

  int ndof() const { return ndof_; }
  int owned() const { return nOwned_; }
  int total() const { return nTotal_; }
  const std::vector<ViscousContact>& contacts() const { return contacts_; }

  // y = A p. p holds nTotal blocks (ghost blocks filled by the caller), y
  // holds nOwned blocks.
  void apply(const double* p, double* y) const {
    const std::size_t nOwnedDof = static_cast<std::size_t>(nOwned_) * ndof_;
    for (std::size_t k = 0; k < nOwnedDof; ++k) y[k] = inertia_[k] * p[k];
    for (const ViscousContact& c : contacts_) {
      applyContact(c, ndof_, p + static_cast<std::size_t>(c.i) * ndof_,
                   p + static_cast<std::size_t>(c.j) * ndof_,
                   y + static_cast<std::size_t>(c.i) * ndof_,
                   c.jOwned ? y + static_cast<std::size_t>(c.j) * ndof_ : nullptr);
    }
  }

  // y -= S p, S the springs' share of the operator (springN n n^T and
  // springT (I - n n^T) on the relative translation of each contact), for p
  // the velocities v_k (nTotal blocks) and y the right-hand side (nOwned
  // blocks). The spring force at
  // the end of the step, F_k - k dt (v_{k+1}.n) n linearised, is
  // F_k - dt k (v_k.n) n - dt k (dv.n) n: the operator holds the last term,
  // this the middle one. Without it the linear step of a stiff spring
  // (dt k >> eta_n, M/dt) is e_{k+1} = e_k - e_{k-1} in its elongation e, an
  // undamped oscillation of period six steps (docs/implicit.md, "The
  // scheme"); with it, e_{k+1} = e_k eta_n / (eta_n + dt k).
  void subtractSpringTerms(const double* p, double* y) const {
    for (const ViscousContact& c : contacts_) {
      if (c.springN == 0.0 && c.springT == 0.0) continue;
      double across[3];
      const double w = relativeVelocity(p + static_cast<std::size_t>(c.i) * ndof_,
                                        p + static_cast<std::size_t>(c.j) * ndof_, c.n, across);
      double s[3];
      for (int a = 0; a < 3; ++a) s[a] = c.springN * w * c.n[a] + c.springT * across[a];
      double* yi = y + static_cast<std::size_t>(c.i) * ndof_;
      for (int a = 0; a < 3; ++a) yi[a] -= s[a];
      if (c.jOwned) {
        double* yj = y + static_cast<std::size_t>(c.j) * ndof_;
        for (int a = 0; a < 3; ++a) yj[a] += s[a];
      }
    }
  }

  // The ndof x ndof diagonal block of every owned sphere (row major, nOwned
  // blocks), built with the same kernel as apply() so the two cannot differ.
  void diagonalBlocks(std::vector<double>& blocks) const {
    const int nd = ndof_;
    const std::size_t bs = static_cast<std::size_t>(nd) * nd;
    blocks.assign(static_cast<std::size_t>(nOwned_) * bs, 0.0);
    for (int k = 0; k < nOwned_; ++k)
      for (int a = 0; a < nd; ++a)
        blocks[k * bs + a * nd + a] = inertia_[static_cast<std::size_t>(k) * nd + a];
    double unit[6], zero[6] = {0, 0, 0, 0, 0, 0}, col[6];
    for (const ViscousContact& c : contacts_) {
      for (int side = 0; side < 2; ++side) {
        if (side == 1 && !c.jOwned) continue;
        const int row = side == 0 ? c.i : c.j;
        for (int b = 0; b < nd; ++b) {
          for (int a = 0; a < nd; ++a) unit[a] = a == b ? 1.0 : 0.0;
          for (int a = 0; a < nd; ++a) col[a] = 0.0;
          if (side == 0)
            applyContact(c, nd, unit, zero, col, nullptr);
          else
            applyContact(c, nd, zero, unit, zero6(), col);
          for (int a = 0; a < nd; ++a) blocks[row * bs + a * nd + b] += col[a];
        }
      }
    }
  }

 private:
  // scratch output for the half of a contact that diagonalBlocks() discards
  static double* zero6() {
    static thread_local double scratch[6];
    for (double& s : scratch) s = 0.0;
    return scratch;
  }

  int nOwned_ = 0;
  int nTotal_ = 0;
  int ndof_ = 3;
  std::vector<double> inertia_;
  std::vector<ViscousContact> contacts_;
};

}  // namespace implicit
}  // namespace sinter
