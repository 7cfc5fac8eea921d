#pragma once
// The inner problem: the energy-optimal strategy of one train with time windows at signals.

#include <string>

#include "inner/strategy.hpp"
#include "inner/time_windows.hpp"
#include "inner/track.hpp"
#include "inner/train.hpp"

namespace ttsep {

class SingleTrainSolver {
 public:
  struct Options {
    double residual_tolerance = 1e-12;  // scaled Newton residual (distance and time, relative)
    int max_newton_iterations = 60;
    int max_active_set_iterations = 0;  // 0: 4 n + 8
    double window_tolerance_s = 1e-7;   // a window counts as met within this
    double multiplier_tolerance = 1e-12;
    // Empty when valid, otherwise a message naming the option.
    std::string validate() const;
  };

  SingleTrainSolver() = default;
  explicit SingleTrainSolver(Options options) : options_(options) {}

  // Never throws: bad input gives kInvalidInput, an impossible timetable kInfeasible.
  Strategy solve(const Train& train, const Track& track, const TimeWindows& windows) const;
  // The same, starting from an earlier result for the same train and track (its
  // `warm_start`); the answer does not depend on the start, only the work does.
  Strategy solve(const Train& train, const Track& track, const TimeWindows& windows,
                 const WarmStart& start) const;
  // The same as solve(train, track, windows, result.warm_start), the answer written into
  // `result`: the new strategy takes over the old one's storage (its vectors and its warm
  // start's), so that a caller that keeps one strategy per train and re-solves it in place
  // (an outer search's evaluation loop) does not allocate them again on every solve. The
  // answer is the one solve() gives, bit for bit; a default-constructed `result` is a cold
  // solve.
  void resolve(const Train& train, const Track& track, const TimeWindows& windows,
               Strategy& result) const;

  // The same problem with the given signals' bounds imposed as equalities (t = bound) and all
  // other windows ignored: one member of the active-set enumeration, used by tests and
  // by the active-set iteration itself. bound_kind[i] says which bound of signals[i].
  Strategy solve_equality(const Train& train, const Track& track, const TimeWindows& windows,
                          const std::vector<int>& signals,
                          const std::vector<BoundKind>& bound_kind) const;

  const Options& options() const { return options_; }

 private:
  // storage: a strategy whose storage the result may take over (null: none); recycle: where
  // the new warm start may be written when the solve succeeds (it may be `start` itself,
  // which is not read after that; null: a new one).
  Strategy solve_with_retries(const Train& train, const Track& track, const TimeWindows& windows,
                              const WarmStart& start, Strategy* storage, WarmStart* recycle) const;
  Strategy solve_once(const Train& train, const Track& track, const TimeWindows& windows,
                      const WarmStart& start, bool brake_exits, Strategy* storage = nullptr,
                      WarmStart* recycle = nullptr) const;
  Options options_;
};

}  // namespace ttsep
