// Every other model combination that names a sintering model gets a creator
// that stops the run with an error naming the combination. Without it
// LIGGGHTS falls back to its generic path, which aborts with the unhelpful
// "Unknown normal model".
#pragma once

#include <cstdint>
#include <string>

namespace LIGGGHTS {
namespace Sintering {

// "model sintering tangential history cohesion sjkr ..." for a hash code.
std::string describeCombination(int64_t hash);

void registerRejectedCombinations(int64_t supportedHash);

}  // namespace Sintering
}  // namespace LIGGGHTS
