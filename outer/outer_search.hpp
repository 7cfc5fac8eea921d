#pragma once
// The outer search: minimise J_1 + J_2 (a fleet: the sum of all J_i) over the free appointed times with a strategy from the
// registry, from one or several starts run on a small std::thread pool, and certify the result.

#include <cstdint>
#include <string>
#include <vector>

#include "outer/certificate.hpp"
#include "outer/progress_sink.hpp"
#include "outer/separation_problem.hpp"

namespace ttsep::outer {

struct OuterSearchOptions {
  std::string strategy = "cobyla";
  int starts = 1;          // start 0: SeparationProblem::default_start(); others: random, seeded
  int threads = 0;         // 0: hardware concurrency; never more than `starts`
  int max_evals = 2000;    // per start
  double max_time_s = 60.0;  // per start; guards max_evals
  double xtol_rel = 1e-9;
  double ftol_rel = 0.0;   // 0: off
  std::uint64_t seed = 20240501;  // starts k >= 1 and NLopt's generator derive from seed and k
  double min_gap_s = 1e-3;        // ordering constraints s_j + min_gap_s <= s_{j+1}
  double bound_margin_s = 1e-3;   // see SeparationProblem
  double initial_step_rel = 0.1;  // initial step as a fraction of each variable's range
  // The guided strategies (cobyla, sbplx; AlgorithmInfo::guided) stop once their best point is
  // certified: KKT residual <= certified_stop_kkt_rel (relative, docs/theory.md §5) and the
  // probe passes. 0: they stop by NLopt's own tests only.
  double certified_stop_kkt_rel = 1e-6;
  // From the default start (and in the polish) the guided strategies search only the free
  // times J depends on there, enlarged where the sensitivities or the probe show that J
  // depends on another. false: all of them. Random starts always search all of them.
  bool active_subset = true;
  // Where NLopt stops a guided strategy by its own test (xtol) at a point the certificate
  // rejects (a kink of J its models cannot cross), the search goes on from there: first on
  // only the free times that certificate names (a focus round: a KKT component above
  // certified_stop_kkt_rel, a probe that lowered J, and the times tied to them by an active
  // coupling), the others held, repeated while J decreases; then on the whole subset again,
  // while that lowers J. Every restart steps at restart_step_rel (of the unit box, or of each
  // time's range). false: the search ends at NLopt's stop.
  bool refocus = true;
  double restart_step_rel = 0.01;
  // No focus round where the certificate at NLopt's stop nearly holds: its probe passed and its
  // KKT residual is <= refocus_kkt_rel. There J is at the optimum far below the benchmark's
  // 1e-9 (the campaigns' optima agree to 2e-12 with and without the rounds), and the rounds
  // would cost 2-4x the search for nothing; the kinks they are for leave residuals of 1e-2.
  double refocus_kkt_rel = 1e-4;
  std::string run_id;             // names the run in progress messages; empty: generated
  std::string scenario;           // the scenario's name, for progress and result messages
  CertificateOptions certificate;
  SingleTrainSolver::Options inner;
  // Empty when valid, otherwise a message naming the option and value.
  std::string validate() const;
};

enum class SearchStatus {
  kConverged,      // a stopping tolerance was met (NLopt success, xtol/ftol; roundoff-limited
                   // counts too when the point is usable), or the certificate stopped a
                   // guided search
  kLimitReached,   // max_evals or max_time_s stopped it; the best point found is reported
  kInfeasible,     // the scenario has no feasible appointed times (message says where)
  kInvalidInput,   // bad options or strategy name
  kFailed,         // no start produced a feasible point (or the algorithm failed)
};
const char* to_string(SearchStatus status);
bool usable(SearchStatus status);  // kConverged or kLimitReached: s and energies are meaningful

struct StartResult {
  int start_index = 0;
  std::vector<double> x0;      // starting free times
  std::vector<double> x;       // best feasible free times of this start
  bool feasible = false;
  double total_energy = 0.0;   // at x, if feasible
  int evaluations = 0;
  int infeasible_evaluations = 0;
  // Evaluations of J by certificate checks during the search (guided strategies; not counted
  // in `evaluations`, and not limited by max_evals).
  int check_evaluations = 0;
  int moved_free_times = 0;    // free times the search moved (all but for a guided subset)
  int focus_rounds = 0;        // OuterSearchOptions::refocus: restarts on a certificate's free times
  int restarts = 0;            // refocus: restarts on the whole subset after focus rounds
  // Where the search's time went (the benchmark's diagnosis of a run that misses its goal):
  // seconds inside the evaluations of J (the inner solves; the rest of wall_s is the search's
  // own work), and the evaluations whose inner solve did not converge (no violation measure)
  // with their seconds.
  double evaluation_s = 0.0;
  int unconverged_evaluations = 0;
  double unconverged_s = 0.0;
  std::string nlopt_result;    // NLopt's return code name, "certified", or "exception"
  std::string message;
  double wall_s = 0.0;
  // The certificate that stopped a guided search, when it was computed at `best` (otherwise
  // computed = false); the result's certificate then is this one, not computed again.
  Certificate certificate;
  // The evaluation at x exactly as the search saw it (so the result and the last progress
  // message agree to the last bit; a re-evaluation could differ in the last digits).
  SeparationEvaluation best;
};

struct SearchSummary {
  SearchStatus status = SearchStatus::kFailed;
  std::string message;
  std::string strategy;
  std::string run_id;
  // s_0 .. s_{n+1} at the best feasible point (a fleet: every pair's, concatenated; empty when
  // not usable)
  std::vector<double> s;
  SeparationEvaluation best;  // the evaluation at s (trains' strategies, energies, gradient)
  Certificate certificate;
  std::vector<StartResult> starts;
  int best_start = -1;
  std::int64_t evaluations = 0;  // over all starts (certificate probes not included)
  double wall_s = 0.0;
  int threads_used = 0;
  std::string short_report() const;
};

// Runs the search. Never throws for a valid problem; progress goes to `sink` (may be null).
SearchSummary run_outer_search(const SeparationProblem& problem, const OuterSearchOptions& options,
                               ProgressSink* sink = nullptr);

}  // namespace ttsep::outer
