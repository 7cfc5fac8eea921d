// The coordinate (compass) search: ttsep's own derivative-free baseline, no NLopt.
//
// Compass search in the sense of Kolda, Lewis and Torczon (SIAM Review 45, 2003): from the
// current point x, try x_j +- h w_j one free time at a time (w_j = the width of s_j's
// feasibility interval, so h is a fraction of each variable's range); the first trial that
// lowers J is taken. A sweep over all free times without any improvement halves h. The search
// stops when every step h w_j is below xtol_rel |x_j| (or ftol, or a limit). A trial outside
// the feasible interval of s_j given its neighbours (bounds and the ordering
// s_{j-1} + gap <= s_j <= s_{j+1} - gap) is rejected without an evaluation, so every point
// evaluated is ordered and inside the bounds; a trial whose inner solve is not optimal is
// rejected like one that does not lower J.
// Only strict improvements are taken, so the result is never worse than the start.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "outer/local_search.hpp"

namespace ttsep::outer::detail {

LocalSearchOutput run_coordinate_search(const LocalSearchInput& input) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const SeparationProblem& problem = *input.problem;
  const OuterSearchOptions& options = *input.options;
  const std::size_t m = static_cast<std::size_t>(problem.n_free());
  const FreeBounds& bounds = problem.bounds();

  LocalSearchOutput out;
  out.result.x0 = input.x0;

  std::vector<double> x = input.x0;
  SeparationEvaluation best;
  bool has_best = false;
  int evaluations = 0, infeasible = 0;

  auto evaluate = [&](const std::vector<double>& y) {
    // Trials surround the current point and move one free time: re-solve only the two trains
    // it touches, restarting from the current point's strategies.
    const auto started = clock::now();
    SeparationEvaluation e = has_best ? problem.evaluate_near(y, best) : problem.evaluate(y);
    const double seconds = std::chrono::duration<double>(clock::now() - started).count();
    out.result.evaluation_s += seconds;
    ++evaluations;
    if (!e.feasible) ++infeasible;
    if (!e.feasible && !e.violation_measured) {
      ++out.result.unconverged_evaluations;
      out.result.unconverged_s += seconds;
    }
    if (input.on_evaluation) input.on_evaluation(e);
    return e;
  };
  auto accept = [&](const std::vector<double>& y, SeparationEvaluation e) {
    x = y;
    best = std::move(e);
    has_best = true;
  };
  auto finish = [&](LocalStop stop, const char* code, std::string message) {
    out.stop = has_best ? stop : LocalStop::kFailed;
    out.result.nlopt_result = code;  // NLopt's vocabulary, so starts read alike in the JSON
    out.result.message = std::move(message);
    out.result.evaluations = evaluations;
    out.result.infeasible_evaluations = infeasible;
    out.result.feasible = has_best;
    if (has_best) {
      out.result.x = x;
      out.result.total_energy = best.total_energy;
      out.result.best = best;
    }
    out.result.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
    return out;
  };

  if (x.size() != m || problem.bound_violation_s(x) > 0.0) {
    return finish(LocalStop::kFailed, "invalid_args", "the start is outside the bounds or not ordered");
  }
  SeparationEvaluation e0 = evaluate(x);
  if (!e0.feasible) {
    return finish(LocalStop::kFailed, "failure", "the start is not feasible: " + e0.message);
  }
  accept(x, std::move(e0));
  if (m == 0) return finish(LocalStop::kConverged, "none", "no free appointed times");

  std::vector<double> width(m);
  for (std::size_t j = 0; j < m; ++j) width[j] = bounds.upper_s[j] - bounds.lower_s[j];
  std::vector<int> direction(m, +1);
  const std::vector<char> all(m, 1);  // the side that last succeeded is tried first
  double h = options.initial_step_rel;

  // True when the step of s_j is below the tolerance (or below what x_j can resolve).
  auto resolved = [&](std::size_t j) {
    const double step = h * width[j];
    const double ulp = std::nextafter(std::abs(x[j]), INFINITY) - std::abs(x[j]);
    return step <= options.xtol_rel * std::abs(x[j]) || step <= 4.0 * ulp;
  };

  for (;;) {
    const double sweep_start_energy = best.total_energy;
    bool improved = false, active = false;
    for (std::size_t j = 0; j < m; ++j) {
      if (resolved(j)) continue;
      active = true;
      double lo = bounds.lower_s[j], hi = bounds.upper_s[j];
      if (problem.ordered_after_previous(static_cast<int>(j))) lo = std::max(lo, x[j - 1] + options.min_gap_s);
      if (j + 1 < m && problem.ordered_after_previous(static_cast<int>(j) + 1)) {
        hi = std::min(hi, x[j + 1] - options.min_gap_s);
      }
      if (problem.coupled()) {  // a fleet: what the other pairs' times leave s_j
        const FreeRange c = problem.coupling_range(static_cast<int>(j), x, all);
        lo = std::max(lo, c.lower_s);
        hi = std::min(hi, c.upper_s);
      }
      for (const int d : {direction[j], -direction[j]}) {
        std::vector<double> y = x;
        y[j] = x[j] + d * h * width[j];
        // Outside: rejected unevaluated (halving h approaches an active bound geometrically;
        // projecting onto the bound would evaluate the extreme runs themselves, which the
        // inner solver finds slow and often cannot solve).
        if (y[j] < lo || y[j] > hi || y[j] == x[j]) continue;
        if (evaluations >= options.max_evals) {
          return finish(LocalStop::kLimit, "maxeval_reached", "stopped at max_evals");
        }
        if (std::chrono::duration<double>(clock::now() - t0).count() >= options.max_time_s) {
          return finish(LocalStop::kLimit, "maxtime_reached", "stopped at max_time_s");
        }
        SeparationEvaluation e = evaluate(y);
        if (e.feasible && e.total_energy < best.total_energy) {
          accept(y, std::move(e));
          direction[j] = d;
          improved = true;
          break;
        }
      }
    }
    if (!active) return finish(LocalStop::kConverged, "xtol_reached", "");
    if (!improved) {
      h *= 0.5;
    } else if (options.ftol_rel > 0.0 &&
               sweep_start_energy - best.total_energy < options.ftol_rel * std::abs(best.total_energy)) {
      return finish(LocalStop::kConverged, "ftol_reached", "");
    }
  }
}

}  // namespace ttsep::outer::detail
