#include "outer/separation_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "inner/phase_integrals.hpp"
#include "inner/two_sided_windows.hpp"
#include "outer/thread_pool.hpp"

namespace ttsep::outer {

namespace {

std::string seconds_text(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

bool same_windows(const TimeWindows& a, const TimeWindows& b) {
  return a.depart_s == b.depart_s && a.arrive_s == b.arrive_s && a.earliest_s == b.earliest_s &&
         a.latest_s == b.latest_s;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

FleetLine TwoTrainLine::fleet() const {
  FleetLine f;
  f.track = track;
  f.trains = {FleetTrain{"leader", leader, 0.0, leader_journey_s},
              FleetTrain{"follower", follower, follower_depart_s, follower_journey_s}};
  if (reference_times_s) f.reference_pair_times_s = std::vector<std::vector<double>>{*reference_times_s};
  return f;
}

SeparationProblem::WarmStarts SeparationProblem::WarmStarts::of(const SeparationEvaluation& e) {
  WarmStarts w;
  for (const Strategy& s : e.trains) w.trains.push_back(s.warm_start);
  return w;
}

SeparationProblem::SeparationProblem(TwoTrainLine line, SingleTrainSolver::Options inner_options,
                                     double bound_margin_s, int threads)
    : SeparationProblem(line.fleet(), inner_options, bound_margin_s, threads) {}

SeparationProblem::SeparationProblem(FleetLine fleet, SingleTrainSolver::Options inner_options,
                                     double bound_margin_s, int threads)
    : fleet_(std::move(fleet)),
      solver_(inner_options),
      bound_margin_s_(bound_margin_s),
      pool_(std::make_shared<ThreadPool>(threads)) {
  if (fleet_.n_trains() >= 2) {
    line_.track = fleet_.track;
    line_.leader = fleet_.trains[0].train;
    line_.follower = fleet_.trains[1].train;
    line_.leader_journey_s = fleet_.trains[0].journey_s;
    line_.follower_depart_s = fleet_.trains[1].depart_s;
    line_.follower_journey_s = fleet_.trains[1].journey_s;
    if (fleet_.reference_pair_times_s && !fleet_.reference_pair_times_s->empty()) {
      line_.reference_times_s = fleet_.reference_pair_times_s->front();
    }
  }
  build();
}

SeparationProblem::~SeparationProblem() = default;

std::string SeparationProblem::train_label(int i) const {
  const std::string& name = fleet_.trains[static_cast<std::size_t>(i)].name;
  if (n_trains() == 2 && (name == "leader" || name == "follower")) return "the " + name;
  return "train '" + name + "'";
}

void SeparationProblem::build() {
  const int k = n_trains();
  const int n = n_sections();
  fastest_.assign(static_cast<std::size_t>(std::max(k, 1)), FastestRun{});
  alone_.assign(static_cast<std::size_t>(std::max(k, 1)), Strategy{});
  if (k < 2) {
    fail("a fleet needs at least 2 trains, it has " + std::to_string(k));
    return;
  }
  std::vector<double> depart, arrive;
  for (const FleetTrain& t : fleet_.trains) {
    depart.push_back(t.depart_s);
    arrive.push_back(t.arrive_s());
  }
  timetable_ = Timetable(n, depart, arrive);
  if (std::string e = fleet_.track.validate(); !e.empty()) {
    fail(e);
    return;
  }
  if (n < 2) {
    fail(std::string(k == 2 ? "the two-train problem" : "a fleet") + " needs at least 2 sections, the track has " +
         std::to_string(n));
    return;
  }
  for (const FleetTrain& t : fleet_.trains) {
    if (std::string e = t.train.validate(t.name); !e.empty()) {
      fail(e);
      return;
    }
  }
  if (!(bound_margin_s_ >= 0.0) || !std::isfinite(bound_margin_s_)) {
    fail("bound_margin_s = " + seconds_text(bound_margin_s_) + ": must be finite and >= 0");
    return;
  }
  for (int i = 0; i < k; ++i) {
    fastest_[static_cast<std::size_t>(i)] =
        fastest_run(PhaseIntegrals(fleet_.trains[static_cast<std::size_t>(i)].train), fleet_.track);
  }
  // A train that cannot drive the line at all has no fastest run (NaN times): no bound, no
  // timetable, and a message that says which train and why instead of NaN comparisons.
  for (int i = 0; i < k; ++i) {
    const FastestRun& f = fastest_[static_cast<std::size_t>(i)];
    if (!f.ok()) {
      fail(fleet_.trains[static_cast<std::size_t>(i)].name + ": cannot drive the line: " + f.message);
      return;
    }
  }
  check_pairs();
  if (feasibility_.ok && coupled()) build_coupling();

  pool_->run(k, [&](int i) {
    const FleetTrain& t = fleet_.trains[static_cast<std::size_t>(i)];
    alone_[static_cast<std::size_t>(i)] =
        solver_.solve(t.train, fleet_.track, TimeWindows::unconstrained(n, t.depart_s, t.arrive_s()));
  });
  cold_starts_.clear();
  for (const Strategy& s : alone_) cold_starts_.push_back(s.warm_start.cold());
}

// Each pair alone (docs/theory.md §4.3): the fixed times and the box of every free time.
void SeparationProblem::check_pairs() {
  const int n = n_sections();
  const bool two = n_trains() == 2;
  bounds_.lower_s.assign(static_cast<std::size_t>(n_free()), 0.0);
  bounds_.upper_s.assign(static_cast<std::size_t>(n_free()), 0.0);
  for (int p = 0; p < timetable_.n_pairs(); ++p) {
    const FleetTrain& a = fleet_.trains[static_cast<std::size_t>(p)];
    const FleetTrain& b = fleet_.trains[static_cast<std::size_t>(p) + 1];
    const std::vector<double>& tau1 = fastest(p).signal_times_s;
    const std::vector<double>& tau2 = fastest(p + 1).signal_times_s;
    const double s0 = a.depart_s;
    const double s1 = b.depart_s;
    const double sn = a.arrive_s();
    const double s_end = b.arrive_s();
    const double t2 = b.journey_s;
    // "s_j" of this pair in messages: plain for two trains.
    const std::string of_pair = two ? "" : " of pair '" + a.name + "'/'" + b.name + "'";
    auto s_name = [&](int j) { return "s_" + std::to_string(j) + of_pair; };

    // Fixed times first: the leading train at x_1 (by s_1) and x_n (at s_n); the following
    // train's journey time and its pass of x_{n-1} (no earlier than s_n).
    if (p == 0 && tau1[n] > a.journey_s) {
      fail(a.name + ": journey_time " + seconds_text(a.journey_s) + " s is shorter than its fastest run " +
           seconds_text(tau1[n]) + " s (by " + seconds_text(tau1[n] - a.journey_s) + " s)");
    }
    if (s0 + tau1[1] > s1) {
      fail(a.name + ": cannot pass x_1 by " + s_name(1) + " = " + seconds_text(s1) + " s (fastest " +
           seconds_text(s0 + tau1[1]) + " s, missed by " + seconds_text(s0 + tau1[1] - s1) + " s)");
    }
    if (tau2[n] > t2) {
      fail(b.name + ": journey_time " + seconds_text(t2) + " s is shorter than its fastest run " +
           seconds_text(tau2[n]) + " s (by " + seconds_text(tau2[n] - t2) + " s)");
    }
    const double latest_n1 = s_end - tau2[n] + tau2[n - 1];
    if (sn > latest_n1) {
      fail(b.name + ": must pass x_" + std::to_string(n - 1) + " no earlier than " + s_name(n) + " = " +
           seconds_text(sn) + " s but can pass it at latest at " + seconds_text(latest_n1) +
           " s (short by " + seconds_text(sn - latest_n1) + " s)");
    }
    if (!(s1 < sn)) {
      fail(b.name + " depart s_1 = " + seconds_text(s1) + " s is not before " + train_label(p) +
           "'s arrival s_n = " + seconds_text(sn) + " s");
    }

    for (int j = 2; j <= n - 1; ++j) {
      const std::size_t i = static_cast<std::size_t>(timetable_.free_index(p, j));
      // The leading train's fastest run counts from its departure (0 for the first train).
      const double lo = std::max(s0 + tau1[j], s1) + bound_margin_s_;
      const double hi = std::min(s_end - tau2[n] + tau2[j - 1], sn) - bound_margin_s_;
      bounds_.lower_s[i] = lo;
      bounds_.upper_s[i] = hi;
      if (!(lo <= hi)) {
        fail(s_name(j) + " has no feasible value: " + train_label(p) + " passes x_" + std::to_string(j) +
             " at the earliest at " + seconds_text(lo) + " s but " + train_label(p + 1) + " must pass x_" +
             std::to_string(j - 1) + " by " + seconds_text(hi) + " s (infeasible by " +
             seconds_text(lo - hi) + " s)");
      }
    }
  }
}

// A middle train i has earliest times e_j = s^{i-1}_{j+1} and latest times l_j = s^i_j at the
// same signals; it can meet them iff e_{j'} + tau_i(x_j) - tau_i(x_{j'}) <= l_j for every
// j' <= j (docs/fleet.md §3). These difference constraints couple adjacent pairs; their
// shortest-path closure gives every free time's exact range and the coupling_range of any
// partial assignment.
void SeparationProblem::build_coupling() {
  const int n = n_sections();
  const int m = n_free();
  const double mu = bound_margin_s_;
  std::vector<double>& lower = bounds_.lower_s;
  std::vector<double>& upper = bounds_.upper_s;
  // First the diagnosis that names the train: each middle train against its pairs' boxes.
  for (int i = 1; i + 1 < n_trains(); ++i) {
    const std::vector<double>& tau = fastest(i).signal_times_s;
    const FleetTrain& t = fleet_.trains[static_cast<std::size_t>(i)];
    auto earliest = [&](int j) {  // the lowest e_j the boxes allow
      if (j + 1 >= n) return fleet_.trains[static_cast<std::size_t>(i) - 1].arrive_s();
      return lower[static_cast<std::size_t>(timetable_.free_index(i - 1, j + 1))];
    };
    auto latest = [&](int j) {  // the highest l_j the boxes allow
      if (j <= 1) return fleet_.trains[static_cast<std::size_t>(i) + 1].depart_s;
      return upper[static_cast<std::size_t>(timetable_.free_index(i, j))];
    };
    double e_run = t.depart_s;  // the earliest train i can pass x_{j} given earliest times
    for (int j = 1; j <= n - 1; ++j) {
      e_run = std::max(e_run + tau[j] - tau[j - 1], earliest(j) + mu);
      if (e_run > latest(j) - mu) {
        fail(train_label(i) + " (between '" + fleet_.trains[static_cast<std::size_t>(i) - 1].name + "' and '" +
             fleet_.trains[static_cast<std::size_t>(i) + 1].name + "') cannot pass x_" + std::to_string(j) +
             " in its window: after its earliest times it passes x_" + std::to_string(j) +
             " at the earliest at " + seconds_text(e_run) + " s, but must have passed it by " +
             seconds_text(latest(j) - mu) + " s (missed by " + seconds_text(e_run - latest(j) + mu) + " s)");
        return;
      }
    }
  }

  for (int i = 1; i + 1 < n_trains(); ++i) {
    const std::vector<double>& tau = fastest(i).signal_times_s;
    for (int j = 1; j <= n - 1; ++j) {
      for (int jp = 1; jp <= j; ++jp) {
        // s^i_j - s^{i-1}_{jp+1} >= tau_i(x_j) - tau_i(x_jp) + mu
        const double gap = tau[j] - tau[jp] + mu;
        const bool later_free = j >= 2;
        const bool earlier_free = jp + 1 <= n - 1;
        if (later_free && earlier_free) {
          coupling_.push_back({timetable_.free_index(i - 1, jp + 1), timetable_.free_index(i, j), gap, j - jp});
        } else if (later_free) {  // e = arrival of train i - 1
          const std::size_t v = static_cast<std::size_t>(timetable_.free_index(i, j));
          lower[v] = std::max(lower[v], fleet_.trains[static_cast<std::size_t>(i) - 1].arrive_s() + gap);
        } else if (earlier_free) {  // l = departure of train i + 1
          const std::size_t v = static_cast<std::size_t>(timetable_.free_index(i - 1, jp + 1));
          upper[v] = std::min(upper[v], fleet_.trains[static_cast<std::size_t>(i) + 1].depart_s - gap);
        } else if (fleet_.trains[static_cast<std::size_t>(i) - 1].arrive_s() + gap >
                   fleet_.trains[static_cast<std::size_t>(i) + 1].depart_s) {
          fail(train_label(i) + " cannot pass x_1 after '" + fleet_.trains[static_cast<std::size_t>(i) - 1].name +
               "' has arrived and before '" + fleet_.trains[static_cast<std::size_t>(i) + 1].name +
               "' departs (missed by " +
               seconds_text(fleet_.trains[static_cast<std::size_t>(i) - 1].arrive_s() + gap -
                            fleet_.trains[static_cast<std::size_t>(i) + 1].depart_s) +
               " s)");
          return;
        }
      }
    }
  }
  if (m == 0) return;
  if (!close_coupling()) return;
  build_speed_coupling();
}

void SeparationProblem::fail(std::string message) {
  feasibility_.ok = false;
  if (feasibility_.message.empty()) feasibility_.message = std::move(message);
}

// The shortest-path closure of the difference constraints (bounds, order, coupling) into
// closure_ and the bounds; false (and the message) where a free time has no value.
bool SeparationProblem::close_coupling() {
  const int m = n_free();
  std::vector<double>& lower = bounds_.lower_s;
  std::vector<double>& upper = bounds_.upper_s;
  // Floyd-Warshall on nodes 0..m-1 (free times) and m (time zero).
  const std::size_t N = static_cast<std::size_t>(m) + 1;
  std::vector<double>& d = closure_;
  d.assign(N * N, kInf);
  auto edge = [&](std::size_t a, std::size_t b, double w) { d[a * N + b] = std::min(d[a * N + b], w); };
  const std::size_t z = static_cast<std::size_t>(m);
  for (std::size_t v = 0; v < N; ++v) d[v * N + v] = 0.0;
  for (std::size_t v = 0; v < z; ++v) {
    edge(z, v, upper[v]);
    edge(v, z, -lower[v]);
    if (timetable_.ordered_after_previous(static_cast<int>(v))) edge(v, v - 1, 0.0);
  }
  for (const Coupling& c : coupling_) {
    edge(static_cast<std::size_t>(c.later), static_cast<std::size_t>(c.earlier), -c.gap_s);
  }
  for (std::size_t via = 0; via < N; ++via) {
    const double* row_via = d.data() + via * N;
    for (std::size_t a = 0; a < N; ++a) {
      const double to_via = d[a * N + via];
      if (to_via == kInf) continue;
      double* row_a = d.data() + a * N;
      for (std::size_t b = 0; b < N; ++b) row_a[b] = std::min(row_a[b], to_via + row_via[b]);
    }
  }
  for (std::size_t v = 0; v < z; ++v) {
    const double lo = -d[v * N + z], hi = d[z * N + v];
    if (d[v * N + v] < 0.0 || !(lo <= hi)) {
      const int iv = static_cast<int>(v);
      const int p = timetable_.pair_of(iv);
      fail("the coupled timetable has no feasible s_" + std::to_string(timetable_.signal_of(iv)) + " of pair '" +
           fleet_.trains[static_cast<std::size_t>(p)].name + "'/'" + fleet_.trains[static_cast<std::size_t>(p) + 1].name +
           "': the trains behind and ahead need it at least " + seconds_text(lo) + " s and at most " +
           seconds_text(hi) + " s (infeasible by " + seconds_text(lo - hi) + " s)");
      return false;
    }
    lower[v] = lo;
    upper[v] = hi;
  }
  return true;
}

double SeparationProblem::speed_cut_latest_lower_s(const SpeedCoupling& c, double earliest_s) const {
  const FleetTrain& t = fleet_.trains[static_cast<std::size_t>(c.train)];
  return least_latest_after_earliest_s(*integrals_[static_cast<std::size_t>(c.train)], fleet_.track, t.arrive_s(),
                                       c.jp, c.j, earliest_s) +
         bound_margin_s_;
}

double SeparationProblem::speed_cut_earliest_upper_s(const SpeedCoupling& c, double latest_s) const {
  const FleetTrain& t = fleet_.trains[static_cast<std::size_t>(c.train)];
  return greatest_earliest_before_latest_s(*integrals_[static_cast<std::size_t>(c.train)], fleet_.track,
                                           t.arrive_s(), c.jp, c.j, latest_s - bound_margin_s_);
}

// The speed coupling (docs/fleet.md §3) of every middle train, where it can bind: an earliest
// time e_j late enough to force a speed at x_j, and an earlier signal x_{j'} closer than the
// full-power run from rest into the highest such speed. Level track only (the inner solver's
// check, inner/active_set.cpp, is level-only too). Its unary parts (a fixed side, or the
// other side at its bound) tighten the bounds, alternating with the closure until neither
// moves; the rest is a cut of coupling_range.
void SeparationProblem::build_speed_coupling() {
  const int n = n_sections();
  const Track& track = fleet_.track;
  integrals_.assign(static_cast<std::size_t>(n_trains()), nullptr);
  if (!track.is_level() || track.has_speed_limits()) return;
  std::vector<double>& lower = bounds_.lower_s;
  std::vector<double>& upper = bounds_.upper_s;
  for (int i = 1; i + 1 < n_trains(); ++i) {
    const FleetTrain& t = fleet_.trains[static_cast<std::size_t>(i)];
    // The inner solver's level engine only (anything else is the real-line path).
    if (t.train.force_limit_mps2 != kInf ||
        (t.train.max_speed_mps != kInf && t.train.max_speed_mps < t.train.top_speed_mps()))
      continue;
    auto pi = std::make_shared<const PhaseIntegrals>(t.train);
    integrals_[static_cast<std::size_t>(i)] = pi;
    for (int j = 2; j <= n - 1; ++j) {
      // e_j = s^{i-1}_{j+1} (the arrival of train i - 1 for j = n - 1).
      const int e_free = j + 1 <= n - 1 ? timetable_.free_index(i - 1, j + 1) : -1;
      const double e_max = e_free >= 0 ? upper[static_cast<std::size_t>(e_free)]
                                       : fleet_.trains[static_cast<std::size_t>(i) - 1].arrive_s();
      const double rest_m = track.signals_m[n] - track.signals_m[j];
      if (!(quickest_to_rest_s(*pi, 0.0, rest_m) > t.arrive_s() - e_max)) continue;  // no speed forced
      const double v_max = least_speed_to_rest_mps(*pi, rest_m, t.arrive_s() - e_max);
      const double v_top = pi->top_speed_mps();
      const double reach_m = pi->power(0.0, std::min(v_top * (1.0 - 1e-9), std::max(v_max, 0.0) * 1.01 + 1.0)).distance_m;
      for (int jp = j - 1; jp >= 1; --jp) {
        if (!(track.signals_m[j] - track.signals_m[jp] < reach_m)) break;
        SpeedCoupling c;
        c.train = i;
        c.jp = jp;
        c.j = j;
        c.earliest = e_free;
        c.earliest_s = e_free >= 0 ? 0.0 : e_max;
        // l_{j'} = s^i_{j'} (the departure of train i + 1 for j' = 1).
        c.latest = jp >= 2 ? timetable_.free_index(i, jp) : -1;
        c.latest_s = jp >= 2 ? 0.0 : fleet_.trains[static_cast<std::size_t>(i) + 1].depart_s;
        speed_coupling_.push_back(c);
      }
    }
  }
  if (speed_coupling_.empty()) return;
  for (int round = 0; round < 20; ++round) {
    bool moved = false;
    for (const SpeedCoupling& c : speed_coupling_) {
      const double e_lo = c.earliest >= 0 ? lower[static_cast<std::size_t>(c.earliest)] : c.earliest_s;
      const double l_hi = c.latest >= 0 ? upper[static_cast<std::size_t>(c.latest)] : c.latest_s;
      if (c.latest >= 0) {
        const double lo = speed_cut_latest_lower_s(c, e_lo);
        double& b = lower[static_cast<std::size_t>(c.latest)];
        if (lo > b + 1e-9) {
          b = lo;
          moved = true;
        }
      }
      if (c.earliest >= 0) {
        const double hi = speed_cut_earliest_upper_s(c, l_hi);
        double& b = upper[static_cast<std::size_t>(c.earliest)];
        if (hi < b - 1e-9) {
          b = hi;
          moved = true;
        }
      }
      if (c.earliest < 0 && c.latest < 0 && speed_cut_latest_lower_s(c, e_lo) > l_hi) {
        fail(train_label(c.train) + " cannot pass x_" + std::to_string(c.jp) + " by " + seconds_text(l_hi) +
             " s and still pass x_" + std::to_string(c.j) + " no earlier than " + seconds_text(e_lo) +
             " s and arrive in time: the speed this forces at x_" + std::to_string(c.j) +
             " needs it to pass x_" + std::to_string(c.jp) + " no earlier than " +
             seconds_text(speed_cut_latest_lower_s(c, e_lo)) + " s (with the margin)");
        return;
      }
    }
    if (!moved) {
      speed_bounds_closed_ = true;
      return;
    }
    for (std::size_t v = 0; v < lower.size(); ++v) {
      if (!(lower[v] <= upper[v])) {
        const int iv = static_cast<int>(v);
        const int p = timetable_.pair_of(iv);
        fail("the coupled timetable has no feasible s_" + std::to_string(timetable_.signal_of(iv)) + " of pair '" +
             fleet_.trains[static_cast<std::size_t>(p)].name + "'/'" +
             fleet_.trains[static_cast<std::size_t>(p) + 1].name +
             "' once a middle train's least speed after its earliest times is counted: it needs at least " +
             seconds_text(lower[v]) + " s and at most " + seconds_text(upper[v]) + " s (infeasible by " +
             seconds_text(lower[v] - upper[v]) + " s)");
        return;
      }
    }
    if (!close_coupling()) return;
  }
}

void SeparationProblem::run_parallel(int count, const std::function<void(int)>& task) const {
  pool_->run(count, task);
}

bool SeparationProblem::alone_ok() const {
  return std::all_of(alone_.begin(), alone_.end(), [](const Strategy& s) { return s.ok(); });
}

double SeparationProblem::alone_energy() const {
  double sum = 0.0;
  for (const Strategy& s : alone_) sum += s.energy;
  return sum;
}

FreeRange SeparationProblem::coupling_range(int i, const std::vector<double>& x,
                                            const std::vector<char>& assigned) const {
  FreeRange r;
  if (!coupled() || closure_.empty()) return r;
  const std::size_t N = static_cast<std::size_t>(n_free()) + 1;
  const std::size_t v = static_cast<std::size_t>(i);
  for (std::size_t a = 0; a + 1 < N; ++a) {
    if (a == v || a >= assigned.size() || !assigned[a]) continue;
    const double lo = x[a] - closure_[v * N + a];
    const double hi = x[a] + closure_[a * N + v];
    if (lo > r.lower_s) {
      r.lower_s = lo;
      r.lower_from = static_cast<int>(a);
    }
    if (hi < r.upper_s) {
      r.upper_s = hi;
      r.upper_from = static_cast<int>(a);
    }
  }
  // The speed coupling: not a difference constraint, so not in the closure; the other side
  // counts at its value where assigned, else at its bound (the index order assigns the
  // earliest times, pair i - 1, before the latest ones, pair i). The slope for the unit-box
  // gradient is a central difference.
  auto is_assigned = [&](int a) { return a >= 0 && static_cast<std::size_t>(a) < assigned.size() && assigned[a]; };
  constexpr double kStep = 1e-4;
  for (const SpeedCoupling& c : speed_coupling_) {
    // With the other side at its bound the cut is in the bounds already (the alternation
    // converged), and costs root solves: only where the other side is assigned.
    if (speed_bounds_closed_ && !(c.latest == i ? is_assigned(c.earliest) : is_assigned(c.latest))) continue;
    if (c.latest == i) {
      const bool from = is_assigned(c.earliest);
      const double e = c.earliest < 0 ? c.earliest_s
                       : from         ? x[static_cast<std::size_t>(c.earliest)]
                                      : bounds_.lower_s[static_cast<std::size_t>(c.earliest)];
      const double lo = speed_cut_latest_lower_s(c, e);
      if (lo > r.lower_s) {
        r.lower_s = lo;
        r.lower_from = from ? c.earliest : -1;
        r.lower_slope = from ? (speed_cut_latest_lower_s(c, e + kStep) - speed_cut_latest_lower_s(c, e - kStep)) /
                                   (2.0 * kStep)
                             : 1.0;
        if (!std::isfinite(r.lower_slope)) r.lower_slope = 1.0;
      }
    } else if (c.earliest == i) {
      const bool from = is_assigned(c.latest);
      const double l = c.latest < 0 ? c.latest_s
                       : from       ? x[static_cast<std::size_t>(c.latest)]
                                    : bounds_.upper_s[static_cast<std::size_t>(c.latest)];
      const double hi = speed_cut_earliest_upper_s(c, l);
      if (hi < r.upper_s) {
        r.upper_s = hi;
        r.upper_from = from ? c.latest : -1;
        r.upper_slope = from ? (speed_cut_earliest_upper_s(c, l + kStep) - speed_cut_earliest_upper_s(c, l - kStep)) /
                                   (2.0 * kStep)
                             : 1.0;
        if (!std::isfinite(r.upper_slope)) r.upper_slope = 1.0;
      }
    }
  }
  return r;
}

double SeparationProblem::bound_violation_s(const std::vector<double>& x) const {
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size() && i < bounds_.lower_s.size(); ++i) {
    worst = std::max({worst, bounds_.lower_s[i] - x[i], x[i] - bounds_.upper_s[i]});
    if (i + 1 < x.size() && ordered_after_previous(static_cast<int>(i) + 1)) {
      worst = std::max(worst, x[i] - x[i + 1]);
    }
  }
  if (x.size() == static_cast<std::size_t>(n_free())) {
    for (const Coupling& c : coupling_) {
      worst = std::max(worst, c.gap_s - (x[static_cast<std::size_t>(c.later)] - x[static_cast<std::size_t>(c.earlier)]));
    }
  }
  return worst;
}

std::vector<double> SeparationProblem::default_start(double min_gap_s) const {
  const int m = n_free();
  std::vector<double> x(static_cast<std::size_t>(m));
  std::vector<char> assigned(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < m; ++i) {
    const Strategy& run = alone(timetable_.pair_of(i));
    const bool have_run = run.ok() && run.signal_times_s.size() == static_cast<std::size_t>(n_sections()) + 1;
    double lo = bounds_.lower_s[i], hi = bounds_.upper_s[i];
    if (coupled()) {
      const FreeRange c = coupling_range(i, x, assigned);
      lo = std::max(lo, c.lower_s);
      hi = std::min(hi, c.upper_s);
    }
    const double guess = have_run ? run.signal_times_s[timetable_.signal_of(i)] : 0.5 * (lo + hi);
    const double gap = std::min(min_gap_s, 0.25 * (hi - lo));
    double v = std::clamp(guess, lo + gap, hi - gap);
    if (ordered_after_previous(i)) v = std::max(v, x[i - 1] + gap);  // increasing; stays below hi (hi increases)
    x[i] = std::min(v, hi);
    assigned[static_cast<std::size_t>(i)] = 1;
  }
  return x;
}

std::vector<double> SeparationProblem::middle(double min_gap_s) const {
  const int m = n_free();
  std::vector<double> x(static_cast<std::size_t>(m));
  std::vector<char> assigned(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < m; ++i) {
    double lo = bounds_.lower_s[i], hi = bounds_.upper_s[i];
    if (coupled()) {
      const FreeRange c = coupling_range(i, x, assigned);
      lo = std::max(lo, c.lower_s);
      hi = std::min(hi, c.upper_s);
      if (ordered_after_previous(i)) lo = std::min(std::max(lo, x[i - 1] + min_gap_s), hi);
    }
    x[i] = 0.5 * (lo + hi);
    assigned[static_cast<std::size_t>(i)] = 1;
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
  const int k = n_trains();
  const std::size_t expected = static_cast<std::size_t>(timetable_.n_pairs() * timetable_.times_per_pair());
  if (!feasibility_.ok) {
    e.violation_s = 1.0;
    e.message = feasibility_.message;
    return e;
  }
  if (s.size() != expected) {
    e.violation_s = 1.0;
    e.message = "s has " + std::to_string(s.size()) + " entries, expected " + std::to_string(expected);
    return e;
  }
  for (double v : s) {
    if (!std::isfinite(v)) {
      e.violation_s = 1.0;
      e.message = "s has a non-finite entry";
      return e;
    }
  }
  const double box = bound_violation_s(free_times(s));
  e.trains.resize(static_cast<std::size_t>(k));
  const WarmStart none;
  pool_->run(k, [&](int i) {
    const WarmStart* w = static_cast<std::size_t>(i) < cold_starts_.size() ? &cold_starts_[static_cast<std::size_t>(i)] : &none;
    if (warm && static_cast<std::size_t>(i) < warm->trains.size()) w = &warm->trains[static_cast<std::size_t>(i)];
    const FleetTrain& t = fleet_.trains[static_cast<std::size_t>(i)];
    e.trains[static_cast<std::size_t>(i)] = solver_.solve(t.train, fleet_.track, timetable_.windows(i, s), *w);
    // (A warm solve that is not optimal is repeated cold inside SingleTrainSolver::solve.)
  });
  return assemble(std::move(e), box);
}

SeparationEvaluation SeparationProblem::evaluate_near(const std::vector<double>& x,
                                                     const SeparationEvaluation& base, bool warm) const {
  const int k = n_trains();
  if (!feasibility_.ok || base.trains.size() != static_cast<std::size_t>(k) || base.s.size() != full_times(x).size()) {
    return evaluate(x);
  }
  for (double v : x) {
    if (!std::isfinite(v)) return evaluate(x);
  }
  SeparationEvaluation e;
  e.s = full_times(x);
  const double box = bound_violation_s(x);
  e.trains.resize(static_cast<std::size_t>(k));
  std::vector<int> solve;
  std::vector<TimeWindows> windows(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) {
    windows[static_cast<std::size_t>(i)] = timetable_.windows(i, e.s);
    if (same_windows(windows[static_cast<std::size_t>(i)], timetable_.windows(i, base.s))) {
      e.trains[static_cast<std::size_t>(i)] = base.trains[static_cast<std::size_t>(i)];
    } else {
      solve.push_back(i);
    }
  }
  const WarmStart none;
  pool_->run(static_cast<int>(solve.size()), [&](int q) {
    const std::size_t i = static_cast<std::size_t>(solve[static_cast<std::size_t>(q)]);
    const FleetTrain& t = fleet_.trains[i];
    const WarmStart& cold = i < cold_starts_.size() ? cold_starts_[i] : none;
    e.trains[i] = solver_.solve(t.train, fleet_.track, windows[i], warm ? base.trains[i].warm_start : cold);
  });
  return assemble(std::move(e), box);
}

SeparationEvaluation SeparationProblem::assemble(SeparationEvaluation e, double box) const {
  const int k = n_trains();
  bool measured = true;
  auto describe = [&measured](const std::string& name, const Strategy& st, double& violation) -> std::string {
    if (st.status == SolveStatus::kInfeasible) {
      const double v = std::isfinite(st.violation.seconds) && st.violation.seconds > 0.0
                           ? st.violation.seconds
                           : 1.0;
      violation = std::max(violation, v);
      return name + " infeasible at x_" + std::to_string(st.violation.signal) + " (" +
             to_string(st.violation.bound) + " time missed by " + seconds_text(v) + " s)";
    }
    violation = std::max(violation, 1.0);
    measured = false;
    return name + " " + to_string(st.status) + (st.message.empty() ? std::string() : ": " + st.message);
  };
  if (k == 2) {
    e.leader = e.trains[0];
    e.follower = e.trains[1];
  }

  bool all_ok = true;
  for (const Strategy& st : e.trains) all_ok = all_ok && st.ok();
  if (!all_ok) {
    double violation = std::max(box, 0.0);
    std::string message;
    for (int i = 0; i < k; ++i) {
      const Strategy& st = e.trains[static_cast<std::size_t>(i)];
      if (st.ok()) continue;
      const std::string& name = fleet_.trains[static_cast<std::size_t>(i)].name;
      if (st.status == SolveStatus::kInvalidInput && e.unsupported.empty()) e.unsupported = name + ": " + st.message;
      message += (message.empty() ? "" : "; ") + describe(name, st, violation);
    }
    e.violation_s = violation > 0.0 ? violation : 1.0;
    e.violation_measured = measured || box > 0.0;
    e.message = message;
    return e;
  }

  e.feasible = true;
  e.violation_s = 0.0;
  e.total_energy = 0.0;
  std::vector<const Strategy*> trains;
  for (const Strategy& st : e.trains) {
    e.train_energy.push_back(st.energy);
    e.total_energy += st.energy;
    trains.push_back(&st);
  }
  if (k == 2) {
    e.leader_energy = e.train_energy[0];
    e.follower_energy = e.train_energy[1];
    e.total_energy = e.leader_energy + e.follower_energy;
  }
  e.gradient = timetable_.gradient(trains);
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
