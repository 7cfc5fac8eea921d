#pragma once
// Internal to the inner solver: the one run left by a window on the bound of what the train
// can do. The blocks are not solved by Newton there: at the bound the block from rest is the
// fastest arc, its price of time is unbounded (J grows like the square root of the time taken
// away from the window) and the block equations are singular.

#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "inner/strategy.hpp"
#include "inner/time_windows.hpp"
#include "inner/track.hpp"

namespace ttsep::detail {

// A window on the bound of what the train can do (to within `tolerance_s`) leaves one run:
// a latest time at the fastest run's own time at a signal it passes braking forces the whole
// fastest run (then a wait at x_n), and an earliest time at the latest possible time at a
// signal passed under full power forces the latest run (a wait at x_0, then the fastest run).
// Returns false when no window forces the whole run; otherwise `out` is that run (optimal)
// or, when it misses another window, infeasible. Only fast_times.signal_times_s is read
// (a warm start carries no more). The forcing window is active with a one-sided sensitivity
// of -inf (latest) or +inf (earliest); wait_time_rel: a wait shorter than this times
// max(1, journey time) is no phase.
bool forced_run(const PhaseIntegrals& integrals, const Track& track, const TimeWindows& w,
                const FastestRun& fast_times, double tolerance_s, double wait_time_rel,
                Strategy& out);

}  // namespace ttsep::detail
