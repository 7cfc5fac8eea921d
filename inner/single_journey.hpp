#pragma once
// Internal to the inner solver: the chain of one block from rest to rest (no pins), where the
// active-set loop starts. The tangent family is a monotone one-dimensional search; tighter
// journeys start Newton at the edge of it.

#include "inner/pinned_chain.hpp"

namespace ttsep::detail {

bool solve_single_journey(ChainContext& ctx, PinnedChain& st);

}  // namespace ttsep::detail
