/* Tangential sintering model for LIGGGHTS 3.8: `tangential sintering`.
   F_t = -eta_t v_t with the tangential viscosity eta_t that the normal
   sintering model computed for this contact (passed in sidata.gammat, the
   way LIGGGHTS' built-in normal models hand damping to tangential ones).
   Setting `tangentialRotation off` (default, the MUSEN law): v_t is the
   translational relative velocity and no torque acts. `on`: v_t is the
   relative velocity of the surfaces at the contact point (with omega x r)
   and the matching torques act on both particles. */
#ifdef TANGENTIAL_MODEL
TANGENTIAL_MODEL(TANGENTIAL_SINTERING,sintering,40)
#else
#ifndef TANGENTIAL_MODEL_SINTERING_H_
#define TANGENTIAL_MODEL_SINTERING_H_

#include "contact_models.h"
#include "tangential_model_base.h"

namespace LIGGGHTS {
namespace ContactModels {

template<>
class TangentialModel<TANGENTIAL_SINTERING> : public TangentialModelBase {
 public:
  static const int MASK = CM_REGISTER_SETTINGS | CM_SURFACES_INTERSECT | CM_SURFACES_CLOSE;

  TangentialModel(LAMMPS* lmp, IContactHistorySetup* hsetup, ContactModelBase* cmb)
      : TangentialModelBase(lmp, hsetup, cmb) {}

  void registerSettings(Settings& settings) {
    settings.registerOnOff("tangentialRotation", rotation_, false);
  }
  void postSettings(IContactHistorySetup*, ContactModelBase*) {}
  void connectToProperties(PropertyRegistry&) {}
  void beginPass(SurfacesIntersectData&, ForceData&, ForceData&) {}
  void endPass(SurfacesIntersectData&, ForceData&, ForceData&) {}
  void surfacesClose(SurfacesCloseData&, ForceData&, ForceData&) {}

  void surfacesIntersect(const SurfacesIntersectData& sidata, ForceData& i_forces,
                         ForceData& j_forces) {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_TANGENTIAL_MODEL;
    const double* en = sidata.en;
    double vt[3];
    if (rotation_) {
      vt[0] = sidata.vtr1;
      vt[1] = sidata.vtr2;
      vt[2] = sidata.vtr3;
    } else {
      // sidata.vn is (v_i - v_j).en, computed by the surface model
      for (int k = 0; k < 3; ++k)
        vt[k] = (sidata.v_i[k] - sidata.v_j[k]) - sidata.vn * en[k];
    }
    const double etaT = sidata.gammat;
    const double Ft[3] = {-etaT * vt[0], -etaT * vt[1], -etaT * vt[2]};
    const double scale = sidata.is_wall ? sidata.area_ratio : 1.0;
    for (int k = 0; k < 3; ++k) {
      i_forces.delta_F[k] += scale * Ft[k];
      if (!sidata.is_wall) j_forces.delta_F[k] -= Ft[k];
    }
    if (!rotation_) return;
    // torque on i: (contact point - x_i) x Ft = -cri (en x Ft); on j: -crj (en x Ft)
    const double enxFt[3] = {en[1] * Ft[2] - en[2] * Ft[1], en[2] * Ft[0] - en[0] * Ft[2],
                             en[0] * Ft[1] - en[1] * Ft[0]};
    for (int k = 0; k < 3; ++k) {
      i_forces.delta_torque[k] += -scale * sidata.cri * enxFt[k];
      if (!sidata.is_wall) j_forces.delta_torque[k] += -sidata.crj * enxFt[k];
    }
  }

 private:
  bool rotation_ = false;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // TANGENTIAL_MODEL_SINTERING_H_
#endif
