// Benchmark control only (never part of the project's build):
// `pair_style gran model hertz_rebuilt tangential history` is LIGGGHTS'
// built-in hertz/history law, unchanged (the normal model derives from
// NormalModel<HERTZ> and adds nothing), but with the whole pair loop compiled
// here, with the plugin's compiler flags.
//
// The Debian library compiles its pair loop with its own flags and keeps the
// model functions out of line; the sintering plugin compiles the whole loop
// itself (-O3, inlined).  Comparing sintering with this rebuilt hertz
// separates "the model is cheaper" from "the compiler flags differ".
//
// It needs its own model id: LIGGGHTS registers its built-in styles when the
// LAMMPS instance is made, after plugins are loaded, so the library's entry
// for hertz/history cannot be replaced.  Id 50 is unused by LIGGGHTS 3.8
// (0-12) and by the sintering plugin (40).
// Built by bench/variants.py (build_hertz_rebuilt) into a scratch directory.
#include "fix_insert_stream.h"  // before pair_gran_base.h (incomplete public header)

#include "contact_models.h"
#include "pair_gran_base.h"

namespace LIGGGHTS {
namespace ContactModels {

const int HERTZ_REBUILT = 50;

template<>
class NormalModel<HERTZ_REBUILT> : public NormalModel<HERTZ> {
 public:
  NormalModel(LAMMPS* lmp, IContactHistorySetup* hsetup, ContactModelBase* cmb)
      : NormalModel<HERTZ>(lmp, hsetup, cmb) {}
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

namespace {

using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

typedef GranStyle<HERTZ_REBUILT, TANGENTIAL_HISTORY> HertzStyle;

PairStyles::IGranularPairStyle* createHertz(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::PairGran* parent,
                                            int64_t hash) {
  return new PairStyles::Granular<ContactModel<HertzStyle> >(lmp, parent, hash);
}

struct RegisterRebuiltHertz {
  RegisterRebuiltHertz() {
    Factory::instance().addNormalModel("hertz_rebuilt", HERTZ_REBUILT);
    PairStyles::Factory::instance().addStyle("gran", HertzStyle::HASHCODE, &createHertz);
  }
};

const RegisterRebuiltHertz registration;

}  // namespace
