#pragma once
// Internal to the inner solver: the exact run of one train on graded track when no time window
// binds (docs/inner-solver.md "Graded track"). The line is cut into segments of constant
// gradient (and at every signal); on each the closed forms of PhaseIntegrals::on_gradient hold.
// The run is power - hold at V - coast - brake, with V the same on every segment (the hold
// survives a non-steep gradient, docs/theory.md §6), the arcs crossing gradient changes with the
// costate jump lambda+ - lambda- = -(alpha/v) (a+ - a-). Everything else is refused by name.

#include <string>

#include "inner/single_train_solver.hpp"

namespace ttsep::detail {

// Never throws. kOptimal only when every condition of docs/theory.md §2 and §6 is verified
// (the signs of eta on every arc, alpha = 0 at the brake, every window met); kInvalidInput
// with a message naming what is not yet solved (a steep section at the hold speed, a journey too
// short for a hold, a binding window, speed or force limits) otherwise.
Strategy solve_graded_journey(const SingleTrainSolver::Options& options, const Train& train,
                              const Track& track, const TimeWindows& windows);

}  // namespace ttsep::detail
