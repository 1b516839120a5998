// Registers the sintering models with the process-wide LIGGGHTS factories
// when the shared library is loaded (LD_PRELOAD, the liggghts-sinter launcher
// or dlopen). Not used in a source-tree build, where LIGGGHTS' own generated
// style headers do the same.
#include "fix_insert_stream.h"  // must precede pair_gran_base.h (incomplete public header)

#include "contact_models.h"
#include "fix_wall_gran_base.h"
#include "pair_gran_base.h"

#include "liggghts_abi_guard.h"
#include "rejected_combinations.h"

namespace {

using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

// The one combination the plugin instantiates.
typedef GranStyle<SINTERING, TANGENTIAL_SINTERING> SinteringStyle;
typedef ContactModel<SinteringStyle> SinteringContact;

PairStyles::IGranularPairStyle* createPair(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::PairGran* parent,
                                           int64_t hash) {
  return new PairStyles::Granular<SinteringContact>(lmp, parent, hash);
}

Walls::IGranularWall* createWall(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::FixWallGran* parent,
                                 int64_t hash) {
  return new Walls::Granular<SinteringContact>(lmp, parent, hash);
}

struct RegisterSinteringStyles {
  RegisterSinteringStyles() {
    Factory& models = Factory::instance();
    models.addNormalModel("sintering", SINTERING);
    models.addTangentialModel("sintering", TANGENTIAL_SINTERING);
    PairStyles::Factory::instance().addStyle("gran", SinteringStyle::HASHCODE, &createPair);
    Walls::Factory::instance().addStyle("gran", SinteringStyle::HASHCODE, &createWall);
    Sintering::registerRejectedCombinations(SinteringStyle::HASHCODE);
  }
};

const RegisterSinteringStyles registration;

}  // namespace
