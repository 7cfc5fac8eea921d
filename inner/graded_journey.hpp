#pragma once
// Internal to the inner solver: the exact run of one train on graded track (docs/inner-solver.md
// "Graded track"), without a binding window or with binding windows as a chain of tangent blocks
// ("Binding windows" there). The line is cut into segments of constant
// gradient (and at every signal); on each the closed forms of PhaseIntegrals::on_gradient hold.
// The run is power - hold at V - coast - brake, with V the same on every segment (the hold
// survives a non-steep gradient, docs/theory.md §6), the arcs crossing gradient changes with the
// costate jump lambda+ - lambda- = -(alpha/v) (a+ - a-). Everything else is refused by name.

#include <memory>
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
// The same from an earlier graded solve's warm start (any other start is ignored), of the same
// train on the same line with the same options: the line's segments, the fastest run and, for
// the same journey time, the run alone are taken from it (bit-identical to computing them),
// and a round that pins the windows one of its rounds pinned begins Newton's method at that
// round's hold speeds and Jacobian (the answer the same to the Newton tolerance). The result's
// warm start is this solve's.
Strategy solve_graded_journey(const SingleTrainSolver::Options& options, const Train& train,
                              const Track& track, const TimeWindows& windows, const WarmStart& start);

// A graded warm start without its pinned rounds (WarmStart::cold).
std::shared_ptr<const GradedStart> cold_part(const std::shared_ptr<const GradedStart>& start);

}  // namespace ttsep::detail
