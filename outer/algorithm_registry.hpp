#pragma once
// The outer search algorithms selectable by name (`--strategy NAME`: the user-facing word stays
// "strategy"; in code they are algorithms, so that inner/'s Strategy, a train's driving
// strategy, has one meaning), without any NLopt type: the
// NLopt adapter (nlopt_strategies.cpp) maps its entries to NLopt algorithms; the coordinate
// search (coordinate_search.cpp) is ttsep's own.

#include <string>
#include <vector>

namespace ttsep::outer {

// How a strategy sees the problem.
enum class Formulation {
  // Variables s_2..s_{n-1} with their feasibility bounds; the ordering s_j < s_{j+1} and the
  // inner solver's violation measure are inequality constraints (COBYLA, SLSQP, MMA).
  kConstrained,
  // Variables u in the unit box, mapped one-to-one onto the ordered feasible set:
  //   s_j = a_j + u_j (hi_j - a_j), a_j = max(lo_j, s_{j-1}),
  // so every point an algorithm may try is feasible and ordered (bound-only algorithms).
  kUnitBox,
};
const char* to_string(Formulation formulation);

// Which implementation runs a strategy.
enum class Backend {
  kNlopt,       // nlopt_strategies.cpp
  kCoordinate,  // coordinate_search.cpp (no NLopt): the baseline of the benchmark
};
const char* to_string(Backend backend);

struct AlgorithmInfo {
  std::string name;
  std::string description;
  Formulation formulation = Formulation::kConstrained;
  bool uses_gradient = false;  // uses the exact sensitivities
  bool global = false;         // a global (space-filling) method: slow, for comparison
  bool random = false;         // uses NLopt's random generator (seeded per start)
  Backend backend = Backend::kNlopt;
  // Derivative-free steps, but the sensitivities stop the search (a certificate check) and
  // choose the free times it moves (nlopt_strategies.cpp; OuterSearchOptions).
  bool guided = false;
};

// Every strategy, in a fixed order (the first is the default).
const std::vector<AlgorithmInfo>& algorithm_registry();
// nullptr when unknown.
const AlgorithmInfo* find_algorithm(const std::string& name);
// "cobyla, sbplx, ..." for messages and --help.
std::string algorithm_names();

}  // namespace ttsep::outer
