#include "inner/single_train_solver.hpp"

#include <limits>
#include <sstream>

#include "inner/active_set.hpp"
#include "inner/graded_journey.hpp"

namespace ttsep {

using detail::failed;
using detail::WarmStartAccess;

std::string SingleTrainSolver::Options::validate() const {
  // Checked on every solve: the stream is built only for a message.
  auto message = [](const char* name, auto value, const char* rule) {
    std::ostringstream o;
    o << name << " = " << value << ": " << rule;
    return o.str();
  };
  if (!(residual_tolerance > 0.0 && residual_tolerance < 1e-3))
    return message("residual_tolerance", residual_tolerance, "must be in (0, 1e-3)");
  if (max_newton_iterations < 1)
    return message("max_newton_iterations", max_newton_iterations, "must be >= 1");
  if (max_active_set_iterations < 0)
    return message("max_active_set_iterations", max_active_set_iterations, "must be >= 0");
  if (!(window_tolerance_s >= 0.0))
    return message("window_tolerance_s", window_tolerance_s, "must be >= 0");
  if (!(multiplier_tolerance >= 0.0))
    return message("multiplier_tolerance", multiplier_tolerance, "must be >= 0");
  return {};
}

namespace {

std::string validate_all(const SingleTrainSolver::Options& options, const Train& train,
                         const Track& track, const TimeWindows& windows) {
  std::string e = options.validate();
  if (e.empty()) e = train.validate();
  if (e.empty()) e = track.validate();
  if (e.empty()) e = windows.validate(track.n_sections());
  // Real-line input goes to detail::solve_graded_journey, which refuses by name what it does
  // not solve (binding speed limits, the force limit, ...): never solved as if it were absent.
  return e;
}

// Level track with no limit binding by construction takes the engine of docs/inner-solver.md;
// anything else (a gradient, a speed limit, a force limit, a maximum speed below the top speed)
// the real-line path.
bool real_line(const Train& train, const Track& track) {
  return !track.is_level() || track.has_speed_limits() ||
         train.force_limit_mps2 != std::numeric_limits<double>::infinity() ||
         // The top speed is a root solve: only a finite maximum speed needs it, and this runs
         // on every solve of the hot path.
         (train.max_speed_mps != std::numeric_limits<double>::infinity() &&
          train.max_speed_mps < train.top_speed_mps());
}

}  // namespace

Strategy SingleTrainSolver::solve(const Train& train, const Track& track,
                                  const TimeWindows& windows) const {
  return solve(train, track, windows, WarmStart{});
}

Strategy SingleTrainSolver::solve(const Train& train, const Track& track,
                                  const TimeWindows& windows, const WarmStart& start) const {
  return solve_with_retries(train, track, windows, start, nullptr, nullptr);
}

void SingleTrainSolver::resolve(const Train& train, const Track& track, const TimeWindows& windows,
                                Strategy& result) const {
  // The start out of the result, whose other storage the new strategy takes over; its own
  // storage becomes the new warm start's once the solve has read it (only where it succeeds
  // the first time: the retries below read the start again).
  WarmStart start = std::move(result.warm_start);
  result.warm_start = WarmStart{};
  Strategy s = solve_with_retries(train, track, windows, start, &result, &start);
  result = std::move(s);
}

Strategy SingleTrainSolver::solve_with_retries(const Train& train, const Track& track,
                                               const TimeWindows& windows, const WarmStart& start,
                                               Strategy* storage, WarmStart* recycle) const {
  auto unsolved = [](const Strategy& x) { return x.status == SolveStatus::kNotConverged; };
  Strategy s = solve_once(train, track, windows, start, WarmStartAccess::brake_exits(start),
                          storage, recycle);
  if (!unsolved(s) || real_line(train, track)) return s;  // real line: one path, nothing to retry
  const WarmStart cold = WarmStartAccess::fastest_only(start);
  // A warm start can lead Newton into the basin of a state the active-set loop cannot leave;
  // the answer must not depend on the start, so the cold path has the last word.
  if (!start.empty()) s = solve_once(train, track, windows, cold, false);
  // A latest time so early that the train must brake into its signal needs blocks that may
  // end in a brake. They are a second pass: the first one's path is the one tested most.
  if (!unsolved(s)) return s;
  bool any_latest = false;
  for (int j = 1; j < track.n_sections(); ++j) any_latest = any_latest || windows.has_latest(j);
  if (any_latest) {
    Strategy b = solve_once(train, track, windows, cold, true);
    if (b.ok()) s = std::move(b);
  }
  return s;  // (every return returns s: the result is built in place, not moved out)
}

Strategy SingleTrainSolver::solve_once(const Train& train, const Track& track,
                                       const TimeWindows& windows, const WarmStart& start,
                                       bool brake_exits, Strategy* storage,
                                       WarmStart* recycle) const {
  if (auto e = validate_all(options_, train, track, windows); !e.empty())
    return failed(SolveStatus::kInvalidInput, e);
  // Graded track has its own path (level track never reaches it, so its results are unchanged).
  if (real_line(train, track)) return detail::solve_graded_journey(options_, train, track, windows, start);
  return detail::solve_active_set(options_, train, track, windows, start, brake_exits, storage,
                                  recycle);
}

Strategy SingleTrainSolver::solve_equality(const Train& train, const Track& track,
                                           const TimeWindows& windows,
                                           const std::vector<int>& signals,
                                           const std::vector<BoundKind>& bound_kind) const {
  if (auto e = validate_all(options_, train, track, windows); !e.empty())
    return failed(SolveStatus::kInvalidInput, e);
  if (signals.size() != bound_kind.size())
    return failed(SolveStatus::kInvalidInput, "signals and bound_kind differ in size");
  if (real_line(train, track)) {
    if (!signals.empty())
      return failed(SolveStatus::kInvalidInput,
                    "track.gradient: pinned windows on graded track are not yet solved exactly "
                    "(`ttsep reference` solves them)");
    return detail::solve_graded_journey(
        options_, train, track,
        TimeWindows::unconstrained(track.n_sections(), windows.depart_s, windows.arrive_s));
  }
  std::vector<detail::Pin> pins;
  for (size_t i = 0; i < signals.size(); ++i) {
    const int j = signals[i];
    if (j <= 0 || j >= track.n_sections())
      return failed(SolveStatus::kInvalidInput, "signal " + std::to_string(j) + " is not intermediate");
    const double t = bound_kind[i] == BoundKind::kLatest ? windows.latest_s[j] : windows.earliest_s[j];
    if (!std::isfinite(t))
      return failed(SolveStatus::kInvalidInput, "signal " + std::to_string(j) + " has no such bound");
    pins.push_back(detail::Pin{j, bound_kind[i], t});
  }
  detail::sort_by_signal(pins);
  return detail::solve_pinned(options_, train, track, windows, pins);
}

}  // namespace ttsep
