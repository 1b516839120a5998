// Benchmark control only (never part of the project's build): LIGGGHTS'
// built-in `model hertz tangential history`, compiled with the plugin's
// compiler flags and registered over the library's own entry when this
// library is loaded (LIGGGHTS prints a "Style collision" warning, expected).
//
// The Debian library compiles its pair loop with its own flags and keeps the
// model functions out of line; the sintering plugin compiles the whole loop
// itself (-O3, inlined).  Comparing sintering with this rebuilt hertz
// separates "the model is cheaper" from "the compiler flags differ".
// Built by bench/profile.py (build_hertz_rebuilt) into a scratch directory.
#include "fix_insert_stream.h"  // before pair_gran_base.h (incomplete public header)

#include "contact_models.h"
#include "pair_gran_base.h"

namespace {

using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

typedef GranStyle<HERTZ, TANGENTIAL_HISTORY> HertzStyle;

PairStyles::IGranularPairStyle* createHertz(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::PairGran* parent,
                                            int64_t hash) {
  return new PairStyles::Granular<ContactModel<HertzStyle> >(lmp, parent, hash);
}

struct RegisterRebuiltHertz {
  RegisterRebuiltHertz() {
    PairStyles::Factory::instance().addStyle("gran", HertzStyle::HASHCODE, &createHertz);
  }
};

const RegisterRebuiltHertz registration;

}  // namespace
