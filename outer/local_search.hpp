#pragma once
// Internal to outer/: one local (or global) run of one strategy from one start. The backends are
// the NLopt adapter (nlopt_strategies.cpp) and the coordinate search (coordinate_search.cpp);
// no NLopt type appears here.

#include <cstdint>
#include <functional>
#include <vector>

#include "outer/outer_search.hpp"
#include "outer/separation_problem.hpp"
#include "outer/algorithm_registry.hpp"

namespace ttsep::outer::detail {

// Called once per objective evaluation, feasible or not, in the calling thread.
using EvaluationCallback = std::function<void(const SeparationEvaluation& evaluation)>;

struct LocalSearchInput {
  const SeparationProblem* problem = nullptr;
  const AlgorithmInfo* strategy = nullptr;
  const OuterSearchOptions* options = nullptr;
  std::vector<double> x0;   // feasible, increasing free times
  std::uint64_t seed = 0;   // NLopt's generator for this start
  // A guided strategy may search a subset of the free times (OuterSearchOptions::active_subset):
  // from the default start and in the polish, which begin where few times matter; a random
  // start is far from the optimum, where the fixed times would have to move later anyway.
  bool active_subset = false;
  EvaluationCallback on_evaluation;
};

// Status of one start, on top of the StartResult fields.
enum class LocalStop { kConverged, kLimit, kFailed };
inline const char* to_string(LocalStop stop) {
  switch (stop) {
    case LocalStop::kConverged: return "converged";
    case LocalStop::kLimit: return "limit";
    case LocalStop::kFailed: return "failed";
  }
  return "?";
}

struct LocalSearchOutput {
  StartResult result;
  LocalStop stop = LocalStop::kFailed;
};

// Runs input.strategy on its backend (Backend in algorithm_registry.hpp).
LocalSearchOutput run_local_search(const LocalSearchInput& input);
// The backends themselves.
LocalSearchOutput run_nlopt_search(const LocalSearchInput& input);
LocalSearchOutput run_coordinate_search(const LocalSearchInput& input);

// The one-to-one map of the unit box onto the ordered feasible set (Formulation::kUnitBox),
// its inverse and the chain rule of a gradient; exposed for tests.
std::vector<double> unit_box_to_times(const SeparationProblem& problem, const std::vector<double>& u,
                                      double min_gap_s);
std::vector<double> times_to_unit_box(const SeparationProblem& problem, const std::vector<double>& x,
                                      double min_gap_s);
std::vector<double> unit_box_gradient(const SeparationProblem& problem, const std::vector<double>& u,
                                      const std::vector<double>& grad_x, double min_gap_s);

// Subplex's variable order for one NLopt run on the moved times index (increasing): the
// positions k in index by decreasing |progress_s[index[k]]|, ties in increasing order;
// exposed for tests.
std::vector<int> subplex_variable_order(const std::vector<int>& index, const std::vector<double>& progress_s);

}  // namespace ttsep::outer::detail
