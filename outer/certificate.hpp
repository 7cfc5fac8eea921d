#pragma once
// The optimality certificate of a claimed outer optimum (docs/theory.md §5): the KKT residual
// from the sensitivities and a perturbation probe.

#include <string>
#include <vector>

#include "outer/separation_problem.hpp"

namespace ttsep::outer {

struct CertificateOptions {
  double bound_tolerance_s = 1e-6;  // a free time this close to a bound counts as at the bound
  double probe_step_s = 0.5;        // +-delta on each free time
  double probe_tolerance_rel = 1e-9;  // a probe may be lower by this times |J| (round-off)
  // A component above this (relative) is examined for a kink with one-sided steps.
  double kink_test_rel = 1e-3;
  double kink_step_s = 1e-3;
  std::string validate() const;
};

struct Certificate {
  bool computed = false;  // false when the point is not feasible
  // Per free time: |dJ/ds_j| when interior; the wrong-signed part at a bound (at the lower
  // bound dJ/ds_j must be >= 0, at the upper <= 0). J/kg per second.
  std::vector<double> kkt_components;
  double kkt_residual = 0.0;      // max of the components
  // kkt_residual over the scale of the sensitivities involved (max of |leader dJ/ds_j|,
  // |follower dJ/ds_j| over j, or 1 when all are 0): near 0 means the trains' prices cancel.
  double kkt_residual_rel = 0.0;
  // Free times where J has a kink at the result (an inner active set changes there, and the
  // multiplier of the window that becomes active does not start at zero): the one-sided
  // slopes bracket zero, so the point is stationary although dJ/ds_j is not 0. Their
  // components are left out of kkt_residual and listed here (free time index + 2: for two
  // trains the j of s_j).
  std::vector<int> kinks;
  // Free times (index + 2, as kinks) whose probe lowered J by more than the tolerance.
  std::vector<int> probe_lower;
  int probes = 0;                  // feasible probes evaluated
  int probes_skipped = 0;          // outside the bounds / ordering, or infeasible
  double probe_worst_change = 0.0;  // min over probes of J(probe) - J(result), J/kg
  bool probe_ok = false;           // no probe lower than the tolerance allows
  // J equals both trains alone (to the probe tolerance): a global optimum, not probed.
  bool at_floor = false;
  int evaluations = 0;  // evaluations of J it made (kink steps and probes, feasible or not)
  std::string short_report() const;
};

// The KKT residual from the sensitivities alone (no evaluation): the first half of certify(),
// before kinks are examined; what a search checks cheaply before it pays for a probe.
struct KktResidual {
  std::vector<double> components;  // as Certificate::kkt_components (kinks not removed)
  double residual = 0.0;           // max of the components
  double scale = 1.0;              // the trains' prices (Certificate::kkt_residual_rel's divisor)
};
// A fleet's free times tied together by couplings active at x (slack <= tolerance_s), as
// groups of two or more (none for two trains).
std::vector<std::vector<int>> coupled_groups(const SeparationProblem& problem, const std::vector<double>& x,
                                             double tolerance_s);

// `at` must be feasible (otherwise: no components).
KktResidual kkt_residual(const SeparationProblem& problem, const SeparationEvaluation& at,
                         const CertificateOptions& options = {});

// `at` must be a feasible evaluation of `problem` (otherwise computed = false).
Certificate certify(const SeparationProblem& problem, const SeparationEvaluation& at,
                    const CertificateOptions& options = {});

}  // namespace ttsep::outer
