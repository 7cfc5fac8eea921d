#include "outer/separation_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "inner/phase_integrals.hpp"

namespace ttsep::outer {

namespace {

std::string seconds_text(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

// Strategy vectors may be short when the inner solver rejected the input.
double at(const std::vector<double>& v, int i) {
  return i >= 0 && static_cast<std::size_t>(i) < v.size() ? v[static_cast<std::size_t>(i)] : 0.0;
}

}  // namespace

SeparationProblem::SeparationProblem(TwoTrainLine line, SingleTrainSolver::Options inner_options,
                                     double bound_margin_s)
    : line_(std::move(line)), solver_(inner_options), bound_margin_s_(bound_margin_s) {
  const int n = n_sections();
  auto fail = [this](std::string message) {
    feasibility_.ok = false;
    if (feasibility_.message.empty()) feasibility_.message = std::move(message);
  };
  if (std::string e = line_.track.validate(); !e.empty()) {
    fail(e);
    return;
  }
  if (n < 2) {
    fail("the two-train problem needs at least 2 sections, the track has " + std::to_string(n));
    return;
  }
  if (std::string e = line_.leader.validate("leader"); !e.empty()) {
    fail(e);
    return;
  }
  if (std::string e = line_.follower.validate("follower"); !e.empty()) {
    fail(e);
    return;
  }
  if (!(bound_margin_s_ >= 0.0) || !std::isfinite(bound_margin_s_)) {
    fail("bound_margin_s = " + seconds_text(bound_margin_s_) + ": must be finite and >= 0");
    return;
  }

  leader_fastest_ = fastest_run(PhaseIntegrals(line_.leader), line_.track);
  follower_fastest_ = fastest_run(PhaseIntegrals(line_.follower), line_.track);
  const std::vector<double>& tau1 = leader_fastest_.signal_times_s;
  const std::vector<double>& tau2 = follower_fastest_.signal_times_s;

  const double s1 = line_.follower_depart_s;
  const double sn = line_.leader_journey_s;
  const double s_end = line_.follower_arrive_s();
  const double t2 = line_.follower_journey_s;

  // Fixed times first: the leader at x_1 (by s_1) and x_n (at s_n); the follower's journey
  // time and its pass of x_{n-1} (no earlier than s_n).
  if (tau1[n] > sn) {
    fail("leader: journey_time " + seconds_text(sn) + " s is shorter than its fastest run " +
         seconds_text(tau1[n]) + " s (by " + seconds_text(tau1[n] - sn) + " s)");
  }
  if (tau1[1] > s1) {
    fail("leader: cannot pass x_1 by s_1 = " + seconds_text(s1) + " s (fastest " +
         seconds_text(tau1[1]) + " s, missed by " + seconds_text(tau1[1] - s1) + " s)");
  }
  if (tau2[n] > t2) {
    fail("follower: journey_time " + seconds_text(t2) + " s is shorter than its fastest run " +
         seconds_text(tau2[n]) + " s (by " + seconds_text(tau2[n] - t2) + " s)");
  }
  const double latest_n1 = s_end - tau2[n] + tau2[n - 1];
  if (sn > latest_n1) {
    fail("follower: must pass x_" + std::to_string(n - 1) + " no earlier than s_" +
         std::to_string(n) + " = " + seconds_text(sn) + " s but can pass it at latest at " +
         seconds_text(latest_n1) + " s (short by " + seconds_text(sn - latest_n1) + " s)");
  }
  if (!(s1 < sn)) {
    fail("follower depart s_1 = " + seconds_text(s1) + " s is not before the leader's arrival s_n = " +
         seconds_text(sn) + " s");
  }

  bounds_.lower_s.resize(static_cast<std::size_t>(n_free()));
  bounds_.upper_s.resize(static_cast<std::size_t>(n_free()));
  for (int j = 2; j <= n - 1; ++j) {
    const double lo = std::max(tau1[j], s1) + bound_margin_s_;
    const double hi = std::min(s_end - tau2[n] + tau2[j - 1], sn) - bound_margin_s_;
    bounds_.lower_s[j - 2] = lo;
    bounds_.upper_s[j - 2] = hi;
    if (!(lo <= hi)) {
      fail("s_" + std::to_string(j) + " has no feasible value: the leader passes x_" +
           std::to_string(j) + " at the earliest at " + seconds_text(lo) +
           " s but the follower must pass x_" + std::to_string(j - 1) + " by " + seconds_text(hi) +
           " s (infeasible by " + seconds_text(lo - hi) + " s)");
    }
  }

  leader_alone_ = solver_.solve(line_.leader, line_.track, TimeWindows::unconstrained(n, 0.0, sn));
  follower_alone_ =
      solver_.solve(line_.follower, line_.track, TimeWindows::unconstrained(n, s1, s_end));
}

std::vector<double> SeparationProblem::full_times(const std::vector<double>& x) const {
  const int n = n_sections();
  std::vector<double> s(static_cast<std::size_t>(n) + 2, 0.0);
  s[0] = 0.0;
  s[1] = line_.follower_depart_s;
  for (int j = 2; j <= n - 1; ++j) s[j] = at(x, j - 2);
  s[n] = line_.leader_journey_s;
  s[n + 1] = line_.follower_arrive_s();
  return s;
}

std::vector<double> SeparationProblem::free_times(const std::vector<double>& s) const {
  std::vector<double> x;
  for (int j = 2; j <= n_sections() - 1; ++j) x.push_back(at(s, j));
  return x;
}

double SeparationProblem::bound_violation_s(const std::vector<double>& x) const {
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size() && i < bounds_.lower_s.size(); ++i) {
    worst = std::max({worst, bounds_.lower_s[i] - x[i], x[i] - bounds_.upper_s[i]});
    if (i + 1 < x.size()) worst = std::max(worst, x[i] - x[i + 1]);
  }
  return worst;
}

std::vector<double> SeparationProblem::default_start(double min_gap_s) const {
  const int m = n_free();
  std::vector<double> x(static_cast<std::size_t>(m));
  const bool have_run = leader_alone_.ok() &&
                        leader_alone_.signal_times_s.size() == static_cast<std::size_t>(n_sections()) + 1;
  for (int i = 0; i < m; ++i) {
    const double lo = bounds_.lower_s[i], hi = bounds_.upper_s[i];
    const double guess = have_run ? leader_alone_.signal_times_s[i + 2] : 0.5 * (lo + hi);
    const double gap = std::min(min_gap_s, 0.25 * (hi - lo));
    double v = std::clamp(guess, lo + gap, hi - gap);
    if (i > 0) v = std::max(v, x[i - 1] + gap);  // increasing; stays below hi (hi increases)
    x[i] = std::min(v, hi);
  }
  return x;
}

SeparationEvaluation SeparationProblem::evaluate(const std::vector<double>& x,
                                                const WarmStarts* warm) const {
  return evaluate_full(full_times(x), warm);
}

SeparationEvaluation SeparationProblem::evaluate_full(const std::vector<double>& s,
                                                     const WarmStarts* warm) const {
  SeparationEvaluation e;
  e.s = s;
  const int n = n_sections();
  if (!feasibility_.ok) {
    e.violation_s = 1.0;
    e.message = feasibility_.message;
    return e;
  }
  if (s.size() != static_cast<std::size_t>(n) + 2) {
    e.violation_s = 1.0;
    e.message = "s has " + std::to_string(s.size()) + " entries, expected " + std::to_string(n + 2);
    return e;
  }
  for (double v : s) {
    if (!std::isfinite(v)) {
      e.violation_s = 1.0;
      e.message = "s has a non-finite entry";
      return e;
    }
  }
  const std::vector<double> x = free_times(s);
  const double box = bound_violation_s(x);

  const std::vector<double> s_leader(s.begin(), s.end() - 1);  // s_0 .. s_n
  const WarmStarts none;
  const WarmStarts& w = warm ? *warm : none;
  e.leader = solver_.solve(line_.leader, line_.track, TimeWindows::leader(s_leader), w.leader);
  e.follower = solver_.solve(line_.follower, line_.track, TimeWindows::follower(s), w.follower);
  // (A warm solve that is not optimal is repeated cold inside SingleTrainSolver::solve.)

  bool measured = true;
  auto describe = [&measured](const char* name, const Strategy& st, double& violation) -> std::string {
    if (st.status == SolveStatus::kInfeasible) {
      const double v = std::isfinite(st.violation.seconds) && st.violation.seconds > 0.0
                           ? st.violation.seconds
                           : 1.0;
      violation = std::max(violation, v);
      return std::string(name) + " infeasible at x_" + std::to_string(st.violation.signal) + " (" +
             to_string(st.violation.bound) + " time missed by " + seconds_text(v) + " s)";
    }
    violation = std::max(violation, 1.0);
    measured = false;
    return std::string(name) + " " + to_string(st.status) +
           (st.message.empty() ? std::string() : ": " + st.message);
  };

  if (!e.leader.ok() || !e.follower.ok()) {
    double violation = std::max(box, 0.0);
    std::string message;
    if (!e.leader.ok()) message = describe("leader", e.leader, violation);
    if (!e.follower.ok()) {
      message += (message.empty() ? "" : "; ") + describe("follower", e.follower, violation);
    }
    e.violation_s = violation > 0.0 ? violation : 1.0;
    e.violation_measured = measured || box > 0.0;
    e.message = message;
    return e;
  }

  e.feasible = true;
  e.violation_s = 0.0;
  e.leader_energy = e.leader.energy;
  e.follower_energy = e.follower.energy;
  e.total_energy = e.leader_energy + e.follower_energy;
  e.gradient.resize(x.size());
  for (int j = 2; j <= n - 1; ++j) {
    // The leader's window at x_j is t <= s_j; the follower's window at x_{j-1} is t >= s_j.
    e.gradient[j - 2] = at(e.leader.d_energy_d_latest, j) + at(e.follower.d_energy_d_earliest, j - 1);
  }
  if (!std::isfinite(e.total_energy)) {
    e.feasible = false;
    e.violation_s = 1.0;
    e.message = "inner solver returned a non-finite energy";
  }
  for (double g : e.gradient) {
    if (!std::isfinite(g)) {
      e.feasible = false;
      e.violation_s = 1.0;
      e.message = "inner solver returned a non-finite sensitivity";
    }
  }
  return e;
}

}  // namespace ttsep::outer
