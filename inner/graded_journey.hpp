#pragma once
// Internal to the inner solver: the exact run of one train on graded track (docs/inner-solver.md
// "Graded track"), without a binding window or with binding windows as a chain of tangent blocks
// ("Binding windows" there). The line is cut into segments of constant
// gradient (and at every signal); on each the closed forms of PhaseIntegrals::on_gradient hold.
// The run is power - hold at V - coast - brake, with V the same on every segment (the hold
// survives a non-steep gradient, docs/theory.md §6), the arcs crossing gradient changes with the
// costate jump lambda+ - lambda- = -(alpha/v) (a+ - a-). Everything else is refused by name.

#include <string>

#include "inner/single_train_solver.hpp"

namespace ttsep::detail {

// Never throws. kOptimal only when every condition of docs/theory.md §2 and §6 is verified
// (the signs of eta on every arc, alpha = 0 at the brake, every window met, every active
// window's multiplier signed); kInvalidInput with a message naming what is not yet solved (a
// steep section at the hold speed, a journey too short for a hold, a pinned block without a
// hold, binding speed limits) otherwise.
Strategy solve_graded_journey(const SingleTrainSolver::Options& options, const Train& train,
                              const Track& track, const TimeWindows& windows);

}  // namespace ttsep::detail
