#include "outer/algorithm_registry.hpp"

namespace ttsep::outer {

const char* to_string(Formulation formulation) {
  switch (formulation) {
    case Formulation::kConstrained: return "constrained";
    case Formulation::kUnitBox: return "unit-box";
  }
  return "unknown";
}

const char* to_string(Backend backend) {
  switch (backend) {
    case Backend::kNlopt: return "nlopt";
    case Backend::kCoordinate: return "coordinate";
  }
  return "unknown";
}

const std::vector<AlgorithmInfo>& algorithm_registry() {
  static const std::vector<AlgorithmInfo> registry = {
      {"cobyla",
       "COBYLA: linear approximations, bounds + ordering + inner-feasibility constraints; "
       "stopped by the certificate, on the free times that matter",
       Formulation::kConstrained, false, false, false, Backend::kNlopt, true},
      {"sbplx",
       "Subplex (Nelder-Mead on subspaces) on the unit-box transformation; stopped by the "
       "certificate, on the free times that matter",
       Formulation::kUnitBox, false, false, false, Backend::kNlopt, true},
      {"bobyqa", "BOBYQA: quadratic models, on the unit-box transformation (needs >= 2 free times)",
       Formulation::kUnitBox, false, false, false},
      {"neldermead", "Nelder-Mead simplex on the unit-box transformation", Formulation::kUnitBox,
       false, false, false},
      {"praxis", "PRAXIS principal-axis method on the unit-box transformation",
       Formulation::kUnitBox, false, false, true},
      {"direct-l", "DIRECT-L (global, deterministic) on the unit-box transformation",
       Formulation::kUnitBox, false, true, false},
      {"crs2", "CRS2 with local mutation (global, random) on the unit-box transformation",
       Formulation::kUnitBox, false, true, true},
      {"slsqp", "SLSQP with the exact sensitivities, bounds + ordering constraints",
       Formulation::kConstrained, true, false, false},
      {"mma", "MMA with the exact sensitivities, bounds + ordering constraints",
       Formulation::kConstrained, true, false, false},
      {"lbfgs", "L-BFGS with the exact sensitivities, on the unit-box transformation",
       Formulation::kUnitBox, true, false, false},
      {"coordinate",
       "Coordinate (compass) search on the times with step halving, no NLopt: the baseline",
       Formulation::kConstrained, false, false, false, Backend::kCoordinate},
  };
  return registry;
}

const AlgorithmInfo* find_algorithm(const std::string& name) {
  for (const AlgorithmInfo& s : algorithm_registry()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::string algorithm_names() {
  std::string text;
  for (const AlgorithmInfo& s : algorithm_registry()) text += (text.empty() ? "" : ", ") + s.name;
  return text;
}

}  // namespace ttsep::outer
