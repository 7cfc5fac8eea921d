#pragma once
// The outer problem of docs/theory.md §4 (two trains) and docs/fleet.md (k trains in a row) as
// a function of the free appointed times.
//
// Two trains: appointed times s_0 = 0 < s_1 < ... < s_{n+1}: the leader departs at 0, passes
// x_j by s_j (j = 1..n-1) and arrives at s_n = T_1; the follower departs at s_1, passes x_{j-1}
// no earlier than s_j (j = 2..n) and arrives at s_{n+1} = s_1 + T_2. The free variables are
// x = (s_2, ..., s_{n-1}) (m = n - 2 of them; none on a two-section line). Objective J_1 + J_2.
// k trains: every consecutive pair has such times (outer/timetable.hpp owns the map from x to
// the trains' windows); x lists the pairs' free times in order, m = (k - 1)(n - 2); the
// objective is the sum of all J_i.
//
// Everything here is deterministic and thread-safe (const member functions only). The k inner
// solves of one evaluation run on a persistent thread pool; each train's result depends on its
// windows and warm start only, never on the thread.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "inner/single_train_solver.hpp"
#include "inner/strategy.hpp"
#include "inner/time_windows.hpp"
#include "inner/track.hpp"
#include "inner/train.hpp"
#include "outer/fleet.hpp"
#include "outer/timetable.hpp"

namespace ttsep::outer {

class ThreadPool;

// The data of one two-train problem (what app's Scenario holds, without file concerns).
struct TwoTrainLine {
  Track track;
  Train leader, follower;
  double leader_journey_s = 0.0;    // T_1 = s_n
  double follower_depart_s = 0.0;   // s_1
  double follower_journey_s = 0.0;  // T_2; the follower arrives at s_{n+1} = s_1 + T_2
  std::optional<std::vector<double>> reference_times_s;  // a given timetable s_0..s_{n+1}

  int n_sections() const { return track.n_sections(); }
  double follower_arrive_s() const { return follower_depart_s + follower_journey_s; }
  // The same line as a fleet of two trains named "leader" and "follower".
  FleetLine fleet() const;
};

// One evaluation of J at all appointed times s. An evaluation is feasible only when every inner
// solve is optimal; otherwise no energy is reported, only how badly s is infeasible.
struct SeparationEvaluation {
  // Every pair's s^p_0 .. s^p_{n+1}, concatenated (two trains: s_0 .. s_{n+1}).
  std::vector<double> s;
  bool feasible = false;
  double total_energy = 0.0;        // J/kg, if feasible
  std::vector<double> train_energy;  // J_i per train in running order, if feasible
  // Two trains only (the first and second train; 0 for fleets): J/kg, if feasible.
  double leader_energy = 0.0, follower_energy = 0.0;
  // dJ/dx for the free variables (if feasible); two trains:
  // leader.d_energy_d_latest[j] + follower.d_energy_d_earliest[j - 1] (Timetable::gradient).
  std::vector<double> gradient;
  // > 0 when infeasible: seconds by which the worst bound is missed (from the feasibility
  // bounds, or the inner solver's violation). NaN-free; 1 s when an inner solve did not converge.
  double violation_s = 0.0;
  // True when violation_s was measured (bounds, or an inner solve reporting kInfeasible); false
  // when an inner solve did not converge and 1 s merely stands for "unknown".
  bool violation_measured = true;
  std::string message;  // why infeasible: which train, which signal, by how many seconds
  // Non-empty when an inner solve refused its problem (kInvalidInput, e.g. a window that binds on
  // graded track, not yet solved exactly): that train's name and the inner message. Not a point
  // of the search: the search stops and reports it (outer_search.cpp).
  std::string unsupported;
  std::vector<Strategy> trains;  // per train, running order
  Strategy leader, follower;     // two trains only: copies of trains[0], trains[1]
};

// Bounds of one free variable (docs/theory.md §4.3 for two trains):
//   lower = max(tau_1(x_j), s_1), upper = min(s_{n+1} - tau_2(x_n) + tau_2(x_{j-1}), s_n).
// Both sequences increase with j, so {lower <= s <= upper, s increasing} is never empty when
// every lower <= upper. For fleets the same per pair, tightened by the coupling between
// pairs to the exact range of each free time (docs/fleet.md §3).
struct FreeBounds {
  std::vector<double> lower_s, upper_s;  // per free time
};

// Why a line has no feasible appointed times at all (fixed times that cannot be met).
struct FeasibilityCheck {
  bool ok = true;
  std::string message;  // names the train(s), the signal and the seconds
};

// The range of one free time given others (SeparationProblem::coupling_range): the bound and
// the free time it comes from (-1: none, a constant).
struct FreeRange {
  double lower_s = -TimeWindows::kNone, upper_s = TimeWindows::kNone;
  int lower_from = -1, upper_from = -1;
  // d(bound)/d(x[from]): 1 for a difference constraint, the slope of the cut for the speed
  // coupling (SpeedCoupling).
  double lower_slope = 1.0, upper_slope = 1.0;
};

// Fleets: a direct coupling between free times of adjacent pairs, x[later] - x[earlier] >=
// gap_s: a middle train's earliest time at x_{j'} (x[earlier] = s^{i-1}_{j'+1}) plus its
// fastest running time to x_j must not exceed its latest time at x_j (x[later] = s^i_j);
// span = j - j'.
struct Coupling {
  int earlier = 0, later = 0;
  double gap_s = 0.0;
  int span = 0;
};

// Fleets, level track: the speed coupling of a middle train (docs/fleet.md §3), not a difference
// constraint: an earliest time e_j (x[earliest], or the fixed earliest_s when earliest < 0) forces
// a least speed at x_j, and the full-power curve into it bounds the latest time l_{j'} at an
// earlier signal from below: l_{j'} >= least_latest_after_earliest_s(e_j) + margin
// (inner/two_sided_windows.hpp; x[latest], or the fixed latest_s when latest < 0).
struct SpeedCoupling {
  int train = 0, jp = 0, j = 0;
  int earliest = -1, latest = -1;
  double earliest_s = 0.0, latest_s = 0.0;
};

class SeparationProblem {
 public:
  // bound_margin_s shrinks every bound inwards (the extreme runs themselves are degenerate
  // for the inner solver); it must be >= 0. threads: the evaluation's pool (0: all cores).
  SeparationProblem(TwoTrainLine line, SingleTrainSolver::Options inner_options = {},
                    double bound_margin_s = 1e-3, int threads = 0);
  SeparationProblem(FleetLine fleet, SingleTrainSolver::Options inner_options = {},
                    double bound_margin_s = 1e-3, int threads = 0);
  ~SeparationProblem();

  const FleetLine& fleet() const { return fleet_; }
  // The first two trains as a two-train line (the whole problem when k = 2).
  const TwoTrainLine& line() const { return line_; }
  const Timetable& timetable() const { return timetable_; }
  int n_trains() const { return fleet_.n_trains(); }
  int n_sections() const { return fleet_.n_sections(); }
  int n_free() const { return timetable_.n_free(); }

  // Fixed times in place, free ones from x (size n_free()); and back.
  std::vector<double> full_times(const std::vector<double>& x) const { return timetable_.all_times(x); }
  std::vector<double> free_times(const std::vector<double>& s) const { return timetable_.free_times(s); }

  const FreeBounds& bounds() const { return bounds_; }
  const FastestRun& fastest(int train) const { return fastest_[static_cast<std::size_t>(train)]; }
  // Each train alone (no intermediate windows): their sum is the lower bound of J.
  const Strategy& alone(int train) const { return alone_[static_cast<std::size_t>(train)]; }
  bool alone_ok() const;
  double alone_energy() const;  // sum over trains (alone_ok() only)
  // Two-train names: the first and the last train.
  const FastestRun& leader_fastest() const { return fastest_.front(); }
  const FastestRun& follower_fastest() const { return fastest_.back(); }
  const Strategy& leader_alone() const { return alone_.front(); }
  const Strategy& follower_alone() const { return alone_.back(); }
  // Is there any feasible s? Checks the fixed times, every free time's range and (fleets) the
  // coupling between pairs.
  const FeasibilityCheck& feasibility() const { return feasibility_; }

  // Largest violation of the bounds, of the ordering within each pair and of the coupling
  // between pairs (<= 0: all met; 0 is returned then).
  double bound_violation_s(const std::vector<double>& x) const;
  // Fleets: the range of free time i that the coupling with the free times marked in
  // `assigned` leaves at x (exact: any value in it extends to a feasible point when the
  // assigned ones are feasible together, docs/fleet.md §3). Two trains: unbounded.
  FreeRange coupling_range(int i, const std::vector<double>& x, const std::vector<char>& assigned) const;
  // Is free time i ordered after free time i - 1 (the same pair)?
  bool ordered_after_previous(int i) const { return timetable_.ordered_after_previous(i); }
  bool coupled() const { return n_trains() > 2; }
  const std::vector<Coupling>& couplings() const { return coupling_; }
  // Where the speed coupling can bind (level track only; empty for two trains).
  const std::vector<SpeedCoupling>& speed_couplings() const { return speed_coupling_; }
  // The cut of a speed coupling: the least latest time given the earliest time (-inf: none),
  // and its inverse, the greatest earliest time given the latest time (+inf: none); both with
  // the margin.
  double speed_cut_latest_lower_s(const SpeedCoupling& c, double earliest_s) const;
  double speed_cut_earliest_upper_s(const SpeedCoupling& c, double latest_s) const;
  // Runs task(i), i = 0..count-1, on the evaluation's pool (the caller works too; tasks may
  // evaluate). Each task's result must depend on its index only.
  void run_parallel(int count, const std::function<void(int)>& task) const;

  // A feasible starting point from the scenario: each pair's leading train's unconstrained run
  // times at the signals, clamped into the bounds (and the coupling) and made strictly
  // increasing (gap: min_gap_s, reduced when the box is narrower).
  std::vector<double> default_start(double min_gap_s = 1e-3) const;
  // A feasible point in the middle of the feasible set (two trains: the middle of each box).
  std::vector<double> middle(double min_gap_s = 1e-3) const;

  // Where the inner solves may restart from (an earlier evaluation's strategies); it changes
  // the work only, never the result.
  struct WarmStarts {
    WarmStarts() = default;
    WarmStarts(WarmStart leader, WarmStart follower) : trains{std::move(leader), std::move(follower)} {}
    std::vector<WarmStart> trains;  // per train, running order
    static WarmStarts of(const SeparationEvaluation& e);
  };

  // J and its gradient at free times x (size n_free()). Never throws for finite x.
  SeparationEvaluation evaluate(const std::vector<double>& x,
                                const WarmStarts* warm = nullptr) const;
  // The same at all times s (size (k - 1)(n + 2)); the fixed entries are taken from s as given.
  SeparationEvaluation evaluate_full(const std::vector<double>& s,
                                     const WarmStarts* warm = nullptr) const;
  // The same at x, re-solving only the trains whose windows differ from `base`'s (a change of
  // one free time touches two trains); the others are copied from base. Re-solved trains start
  // from base's strategies when warm. base must be an evaluation of this problem. Cold, the
  // result is bit-identical to evaluate(x) when base was a cold evaluation too.
  SeparationEvaluation evaluate_near(const std::vector<double>& x, const SeparationEvaluation& base,
                                     bool warm = true) const;

 private:
  void build();
  void check_pairs();
  void build_coupling();
  // Records that no timetable exists; the first reason found is the one reported.
  void fail(std::string message);
  bool close_coupling();
  void build_speed_coupling();
  SeparationEvaluation assemble(SeparationEvaluation e, double box) const;
  std::string train_label(int i) const;

  FleetLine fleet_;
  TwoTrainLine line_;
  Timetable timetable_;
  SingleTrainSolver solver_;
  double bound_margin_s_;
  std::shared_ptr<ThreadPool> pool_;
  std::vector<FastestRun> fastest_;
  FreeBounds bounds_;
  FeasibilityCheck feasibility_;
  std::vector<Strategy> alone_;
  // Per train: what a cold solve may start from without any change to its result (the alone
  // solve's WarmStart::cold(): on graded track its line and run alone at the journey time).
  std::vector<WarmStart> cold_starts_;
  std::vector<Coupling> coupling_;
  std::vector<SpeedCoupling> speed_coupling_;
  bool speed_bounds_closed_ = false;  // the bounds contain every speed cut at the other's bound
  std::vector<std::shared_ptr<const PhaseIntegrals>> integrals_;  // per train (speed coupling)
  // The shortest-path closure of all constraints (node m: the zero time):
  // s_b - s_a <= closure_[a (m + 1) + b].
  std::vector<double> closure_;
};

}  // namespace ttsep::outer
