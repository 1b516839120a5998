// The linear system of one implicit step, matrix-free:
//
//     A = M/dt + C,     C = sum over contacts of the contact's viscous block
//
// Every contact couples the velocities of its two spheres exactly as the
// sintering law's dashpots do (MODEL.md 2, sintering_pair_forces.h): with the
// unit normal n from i to j and the relative velocity at the contact
//     w   = (v_i - v_j)                                       (translation only)
//     w   = (v_i - v_j) + (c_i omega_i + c_j omega_j) x n    (tangentialRotation on)
// the force on i is  -eta_n (w.n) n - eta_t (w - (w.n) n),  j gets the
// opposite, and with rotation the torques are c_i n x F_t on i and c_j n x F_t
// on j (F_t the tangential force on i). A p is the negative of that
// generalised force for velocities p, so A is symmetric positive definite
// (M > 0, C positive semi-definite). eta_n may include dt times an elastic
// stiffness (a neck beyond the end of sintering), which makes the elastic
// force implicit in the position as well.
//
// Degrees of freedom per sphere: 3 (translation) or 6 (translation, then
// rotation). Spheres are numbered 0..nOwned-1 (rows of this rank) followed by
// ghost copies; a contact adds its reaction row for j only if j is owned.
// Pure C++: no LIGGGHTS, no MPI.
#pragma once

#include <cstddef>
#include <vector>

namespace sinter {
namespace implicit {

struct ViscousContact {
  int i = 0;            // owned sphere
  int j = 0;            // owned or ghost sphere
  bool jOwned = true;   // add the row of j (false for ghosts: their owner does)
  double n[3] = {0.0, 0.0, 1.0};  // unit normal from i to j
  double etaN = 0.0;    // normal coefficient [N s/m]
  double etaT = 0.0;    // tangential viscosity [N s/m]
  double ci = 0.0;      // lever arm from centre i to the contact plane
  double cj = 0.0;      // lever arm from centre j to the contact plane
};

// y_i += A_c p and (if yj) y_j += A_c p for one contact; pi, pj are the
// velocity blocks of the two spheres (ndof entries each).
inline void applyContact(const ViscousContact& c, int ndof, const double* pi,
                         const double* pj, double* yi, double* yj) {
  const double* n = c.n;
  double w[3] = {pi[0] - pj[0], pi[1] - pj[1], pi[2] - pj[2]};
  const double vn = w[0] * n[0] + w[1] * n[1] + w[2] * n[2];
  for (int k = 0; k < 3; ++k) w[k] -= vn * n[k];
  if (ndof == 6) {
    const double s[3] = {c.ci * pi[3] + c.cj * pj[3], c.ci * pi[4] + c.cj * pj[4],
                         c.ci * pi[5] + c.cj * pj[5]};
    // + s x n
    w[0] += s[1] * n[2] - s[2] * n[1];
    w[1] += s[2] * n[0] - s[0] * n[2];
    w[2] += s[0] * n[1] - s[1] * n[0];
  }
  double g[3];
  for (int k = 0; k < 3; ++k) g[k] = c.etaN * vn * n[k] + c.etaT * w[k];
  for (int k = 0; k < 3; ++k) yi[k] += g[k];
  if (yj)
    for (int k = 0; k < 3; ++k) yj[k] -= g[k];
  if (ndof == 6) {
    // eta_t (n x w): minus the torque per unit lever arm
    const double t[3] = {c.etaT * (n[1] * w[2] - n[2] * w[1]),
                         c.etaT * (n[2] * w[0] - n[0] * w[2]),
                         c.etaT * (n[0] * w[1] - n[1] * w[0])};
    for (int k = 0; k < 3; ++k) yi[3 + k] += c.ci * t[k];
    if (yj)
      for (int k = 0; k < 3; ++k) yj[3 + k] += c.cj * t[k];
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
  // M/dt of an owned sphere: mass/dt for translation, moment of inertia/dt
  // for rotation.
  void setInertia(int k, double massOverDt, double momentOverDt) {
    double* d = &inertia_[static_cast<std::size_t>(k) * ndof_];
    for (int a = 0; a < 3; ++a) d[a] = massOverDt;
    for (int a = 3; a < ndof_; ++a) d[a] = momentOverDt;
  }
  void addContact(const ViscousContact& c) { contacts_.push_back(c); }

  int ndof() const { return ndof_; }
  int owned() const { return nOwned_; }
  int total() const { return nTotal_; }
  const std::vector<ViscousContact>& contacts() const { return contacts_; }
  std::vector<ViscousContact>& contacts() { return contacts_; }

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
