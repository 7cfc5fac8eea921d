// Tests of the inner solver against the seed's tables, a forward ODE integration of the
// returned controls, exhaustive active-set enumeration and finite differences.

#include "inner/single_train_solver.hpp"

#include <limits>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>

#include <Eigen/Dense>

#include "expect_close.hpp"
#include "forward_integration.hpp"
#include "random_trains.hpp"
#include "inner/banded_lu.hpp"
#include "inner/block_model.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "random_blocks.hpp"

namespace ttsep {
namespace {

const Track kSeedTrack{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
const std::vector<double> kSeedTimes{0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0};

Train seed_train() { return Train{3.0, 0.3, 6.75e-3, 0.0, 5e-5}; }

// dJ/d(one time of w) by a central difference of step step_s; each shifted solve must succeed.
double central_energy_slope(const Train& tr, const Track& tk, const TimeWindows& w,
                            const std::function<double&(TimeWindows&)>& time, double step_s) {
  double e[2];
  for (int k = 0; k < 2; ++k) {
    TimeWindows v = w;
    time(v) += k == 0 ? step_s : -step_s;
    const Strategy s = SingleTrainSolver().solve(tr, tk, v);
    EXPECT_TRUE(s.ok()) << s.short_report();
    e[k] = s.energy;
  }
  return (e[0] - e[1]) / (2.0 * step_s);
}
double& depart_of(TimeWindows& v) { return v.depart_s; }
double& arrive_of(TimeWindows& v) { return v.arrive_s; }

// Printed digits: |a - b| <= half a unit of the last printed digit.
void expect_printed(double value, double printed, double unit) {
  EXPECT_LE(std::abs(value - printed), 0.5 * unit + 1e-12) << value << " printed as " << printed;
}

TEST(SingleTrainSolver, SeedExample1Leader) {
  std::vector<double> s(kSeedTimes.begin(), kSeedTimes.begin() + 5);
  const Strategy st = SingleTrainSolver().solve(seed_train(), kSeedTrack, TimeWindows::leader(s));
  ASSERT_TRUE(st.ok()) << st.message;
  const double v[] = {23.5634, 23.5634, 20.1442, 10.9013};
  const double u[] = {23.5634, 21.8984, 15.9814};
  const double t[] = {0.0, 8.82, 36.00, 60.00, 72.00};
  for (int j = 0; j < 4; ++j) expect_printed(st.hold_speeds_mps[j], v[j], 1e-4);
  for (int j = 0; j < 3; ++j) expect_printed(st.signal_speeds_mps[j + 1], u[j], 1e-4);
  expect_printed(st.brake_speed_mps, 5.2714, 1e-4);
  for (int j = 0; j < 5; ++j) expect_printed(st.signal_times_s[j] / 100.0, t[j], 1e-2);
  EXPECT_CLOSE(st.energy, 4334.387, 0.0, 1e-3);
  EXPECT_EQ(st.active, (std::vector<int>{2, 3}));
  for (const Block& b : st.blocks) EXPECT_STREQ(b.shape, "tangent");  // a hold in every block
}

TEST(SingleTrainSolver, SeedExample2Follower) {
  const Strategy st =
      SingleTrainSolver().solve(seed_train(), kSeedTrack, TimeWindows::follower(kSeedTimes));
  ASSERT_TRUE(st.ok()) << st.message;
  const double v[] = {8.2085, 26.4822, 26.4822, 26.4822};
  const double u[] = {18.9496, 26.4822, 26.4822};
  const double t[] = {12.00, 36.00, 60.27, 78.39, 84.00};
  for (int j = 0; j < 4; ++j) expect_printed(st.hold_speeds_mps[j], v[j], 1e-4);
  for (int j = 0; j < 3; ++j) expect_printed(st.signal_speeds_mps[j + 1], u[j], 1e-4);
  expect_printed(st.brake_speed_mps, 16.5902, 1e-4);
  for (int j = 0; j < 5; ++j) expect_printed(st.signal_times_s[j] / 100.0, t[j], 1e-2);
  EXPECT_CLOSE(st.energy, 5414.535, 0.0, 1e-3);
  EXPECT_EQ(st.active, (std::vector<int>{1}));
}

// Hold speeds fall across an active latest time and rise across an active earliest time,
// and the crossing speed is the tangents' intersection (seed eqs 4.22 and 6.31).
TEST(SingleTrainSolver, SeedCrossingSpeedsAreTangentIntersections) {
  const Train tr = seed_train();
  std::vector<double> s(kSeedTimes.begin(), kSeedTimes.begin() + 5);
  const Strategy st = SingleTrainSolver().solve(tr, kSeedTrack, TimeWindows::leader(s));
  ASSERT_TRUE(st.ok());
  for (size_t i = 0; i < st.active.size(); ++i) {
    const double a = st.blocks[i].hold_speed_mps, b = st.blocks[i + 1].hold_speed_mps;
    const double u = (tr.psi(a) - tr.psi(b)) / (tr.phi_slope(a) - tr.phi_slope(b));
    EXPECT_CLOSE(st.signal_speeds_mps[st.active[i]], u, 1e-9);
    EXPECT_GT(a, b);
  }
  EXPECT_CLOSE(st.brake_speed_mps, tr.psi(st.blocks.back().hold_speed_mps) /
                                       tr.phi_slope(st.blocks.back().hold_speed_mps), 1e-12);
}

// The costate line of a tangent block is the tangent of phi at its hold speed (lambda = phi'(V),
// mu = psi(V)), and an active bound's sensitivity is the jump of mu across it (docs/theory.md
// §2.2, §3): on the seed's examples every sensitivity is a difference of psi at hold speeds.
TEST(SingleTrainSolver, SeedSensitivitiesArePsiDifferencesOfTheHoldSpeeds) {
  const Train tr = seed_train();
  std::vector<double> s(kSeedTimes.begin(), kSeedTimes.begin() + 5);
  for (const TimeWindows& w : {TimeWindows::leader(s), TimeWindows::follower(kSeedTimes)}) {
    const Strategy st = SingleTrainSolver().solve(tr, kSeedTrack, w);
    ASSERT_TRUE(st.ok()) << st.message;
    ASSERT_EQ(st.blocks.size(), st.active.size() + 1);
    for (const Block& b : st.blocks) {
      ASSERT_TRUE(b.has_hold);
      EXPECT_CLOSE(b.lambda, tr.phi_slope(b.hold_speed_mps), 1e-9);
      EXPECT_CLOSE(b.mu, tr.psi(b.hold_speed_mps), 1e-9);
    }
    for (size_t i = 0; i < st.active.size(); ++i) {
      const int j = st.active[i];
      const double jump = tr.psi(st.blocks[i + 1].hold_speed_mps) - tr.psi(st.blocks[i].hold_speed_mps);
      const double dj = st.active_bound[i] == BoundKind::kLatest ? st.d_energy_d_latest[static_cast<size_t>(j)]
                                                                 : st.d_energy_d_earliest[static_cast<size_t>(j)];
      EXPECT_CLOSE(dj, jump, 1e-9);
      EXPECT_TRUE(st.active_bound[i] == BoundKind::kLatest ? dj < 0.0 : dj > 0.0) << "signal " << j;
    }
    EXPECT_CLOSE(st.d_energy_d_depart, tr.psi(st.blocks.front().hold_speed_mps), 1e-9);
    EXPECT_CLOSE(st.d_energy_d_arrive, -tr.psi(st.blocks.back().hold_speed_mps), 1e-9);
  }
}

void expect_forward_agrees(const Train& tr, const Track& tk, const TimeWindows& w,
                           const Strategy& st, double rel = 1e-6) {
  const auto fw = testing::integrate_forward(tr, tk, st, w.depart_s);
  ASSERT_TRUE(fw.ok);
  const int n = tk.n_sections();
  const double tscale = w.arrive_s - w.depart_s;
  for (int j = 1; j < n; ++j) {
    EXPECT_CLOSE(fw.signal_times_s[j] - w.depart_s, st.signal_times_s[j] - w.depart_s, rel,
                 1e-9 * tscale)
        << "signal " << j;
  }
  EXPECT_CLOSE(fw.stop_position_m, tk.signals_m[n], rel) << "stop position";
  EXPECT_CLOSE(fw.stop_time_s - w.depart_s, w.arrive_s - w.depart_s, rel) << "arrival time";
  EXPECT_CLOSE(fw.energy, st.energy, rel) << "energy";
}

TEST(SingleTrainSolver, SeedExamplesAgreeWithForwardIntegration) {
  const Train tr = seed_train();
  std::vector<double> s(kSeedTimes.begin(), kSeedTimes.begin() + 5);
  for (const TimeWindows& w : {TimeWindows::leader(s), TimeWindows::follower(kSeedTimes)}) {
    const Strategy st = SingleTrainSolver().solve(tr, kSeedTrack, w);
    ASSERT_TRUE(st.ok());
    expect_forward_agrees(tr, kSeedTrack, w, st);
  }
}

// ---- random instances ------------------------------------------------------------------

struct Instance {
  Train train;
  Track track;
  TimeWindows windows;
  std::string kind;
};

Train random_train(std::mt19937_64& rng) {
  return testing::random_train(rng, {0.5, 3.0, 0.2, 0.6, 2e-3, 1e-2, 1e-5, 3e-4, 1e-5, 1e-4, 0.0, 0.1});
}

// Windows built around the fastest run and the unconstrained optimum so that they are
// feasible by construction, some of them tight enough to leave blocks without a hold.
Instance random_instance(std::mt19937_64& rng, int index, int max_sections = 30) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Instance in;
  in.train = random_train(rng);
  const int n = 3 + static_cast<int>(u01(rng) * (max_sections - 2)) % (max_sections - 2);
  in.track.signals_m = {0.0};
  const bool short_line = index % 3 == 0;
  for (int j = 0; j < n; ++j) {
    const double len = short_line ? 800.0 + 3200.0 * u01(rng) : 800.0 + 39200.0 * u01(rng);
    in.track.signals_m.push_back(in.track.signals_m.back() + len);
  }
  const PhaseIntegrals integrals(in.train);
  const FastestRun fr = fastest_run(integrals, in.track);
  const double slack = index % 4 == 0 ? 1.01 + 0.1 * u01(rng) : 1.05 + 0.8 * u01(rng);
  const double total = fr.journey_time_s() * slack;
  const double depart = 100.0 * u01(rng);
  const Strategy alone = SingleTrainSolver().solve(
      in.train, in.track, TimeWindows::unconstrained(n, depart, depart + total));
  in.windows = TimeWindows::unconstrained(n, depart, depart + total);
  EXPECT_TRUE(alone.ok()) << alone.message;
  if (!alone.ok()) return in;
  const int mode = index % 3;
  in.kind = mode == 0 ? "latest" : mode == 1 ? "earliest" : "both";
  for (int j = 1; j < n; ++j) {
    if (u01(rng) < 0.35) continue;
    const double fast = depart + fr.signal_times_s[j];
    const double slow = depart + total - (fr.journey_time_s() - fr.signal_times_s[j]);
    const double mid = alone.signal_times_s[j];
    const double f = 0.02 + 1.1 * u01(rng);
    // Where the unconstrained run is itself the fastest possible (full power from rest, or
    // the final brake) a window between the two would be met only by that one run.
    if (mode == 0 || (mode == 2 && u01(rng) < 0.5)) {
      if (mid - fast > 1.0) in.windows.latest_s[j] = fast + f * (mid - fast);
    } else {
      if (slow - mid > 1.0) in.windows.earliest_s[j] = slow - f * (slow - mid);
    }
  }
  if (mode == 2) {
    // Two-sided windows around a run known to exist: the optimum of the one-sided windows
    // just drawn. Some windows pin it, some leave room on either side.
    const Strategy ref = SingleTrainSolver().solve(in.train, in.track, in.windows);
    in.windows = TimeWindows::unconstrained(n, depart, depart + total);
    if (!ref.ok()) return in;
    for (int j = 1; j < n; ++j) {
      if (u01(rng) < 0.3) continue;
      const double t = ref.signal_times_s[j];
      const double span = std::max(1.0, 0.05 * (t - depart));
      if (u01(rng) < 0.8) in.windows.earliest_s[j] = t - span * u01(rng) * u01(rng);
      if (u01(rng) < 0.8) in.windows.latest_s[j] = t + span * u01(rng) * u01(rng);
    }
  }
  return in;
}

bool windows_met(const Strategy& st, const TimeWindows& w, double tol) {
  for (size_t j = 1; j + 1 < st.signal_times_s.size(); ++j) {
    if (st.signal_times_s[j] > w.latest_s[j] + tol) return false;
    if (st.signal_times_s[j] < w.earliest_s[j] - tol) return false;
  }
  return true;
}

TEST(SingleTrainSolver, RandomInstancesAgreeWithForwardIntegration) {
  std::mt19937_64 rng(20261212);
  int solved = 0, blocks = 0, no_hold = 0, active = 0, unsolved = 0;
  const int count = 280;
  for (int i = 0; i < count; ++i) {
    const Instance in = random_instance(rng, i);
    const Strategy st = SingleTrainSolver().solve(in.train, in.track, in.windows);
    // The windows are feasible by construction, so the only acceptable failures are an
    // iteration that gave up, or windows whose optimum would stop on the way (no dwell in
    // the model); either must report no numbers.
    ASSERT_NE(st.status, SolveStatus::kInvalidInput) << st.message;
    ASSERT_NE(st.status, SolveStatus::kInfeasible) << "instance " << i << ": " << st.message;
    if (!st.ok()) {
      ++unsolved;
      EXPECT_TRUE(st.phases.empty() && st.signal_times_s.empty());
      std::printf("[ random ] unsolved %d (%s, %d sections): %s\n", i, in.kind.c_str(),
                  in.track.n_sections(), st.message.c_str());
      continue;
    }
    ++solved;
    blocks += static_cast<int>(st.blocks.size());
    no_hold += st.blocks_without_hold();
    active += static_cast<int>(st.active.size());
    EXPECT_TRUE(windows_met(st, in.windows, 1e-6)) << "instance " << i;
    SCOPED_TRACE("instance " + std::to_string(i));
    expect_forward_agrees(in.train, in.track, in.windows, st);
  }
  std::printf("[ random ] %d of %d instances solved, %d blocks (%d without hold), %d active "
              "windows, %d unsolved\n",
              solved, count, blocks, no_hold, active, unsolved);
  EXPECT_GT(no_hold, 10) << "the sample must exercise blocks without a hold phase";
  // Known gap (see README): a leader whose run brakes into a signal and then stops at x_n
  // with a further pin before it is not solved yet.
  // Guard against regressions: 279 of 280 are solved now.
  EXPECT_GE(solved, 279);
}

// ---- optimality by enumeration -----------------------------------------------------------

TEST(SingleTrainSolver, CheapestFeasibleActiveSetIsReturned) {
  std::mt19937_64 rng(7);
  int checked = 0, feasible_sets = 0;
  for (int i = 0; i < 40 && checked < 20; ++i) {
    Instance in = random_instance(rng, i, 8);
    const int n = in.track.n_sections();
    if (n > 8) continue;
    // Every signal is inactive or has one of its bounds active: all combinations.
    std::vector<int> with_bound;
    std::vector<std::vector<BoundKind>> options;
    for (int j = 1; j < n; ++j) {
      std::vector<BoundKind> o;
      if (in.windows.has_earliest(j)) o.push_back(BoundKind::kEarliest);
      if (in.windows.has_latest(j)) o.push_back(BoundKind::kLatest);
      if (o.empty()) continue;
      with_bound.push_back(j);
      options.push_back(o);
    }
    const SingleTrainSolver solver;
    const Strategy best = solver.solve(in.train, in.track, in.windows);
    if (best.status == SolveStatus::kNotConverged) continue;
    ASSERT_TRUE(best.ok()) << best.message;
    double cheapest = std::numeric_limits<double>::infinity();
    const int m = static_cast<int>(with_bound.size());
    std::vector<int> state(m, 0);  // 0: inactive, k: options[.][k-1]
    while (true) {
      std::vector<int> sig;
      std::vector<BoundKind> kd;
      for (int k = 0; k < m; ++k) {
        if (state[k] > 0) {
          sig.push_back(with_bound[k]);
          kd.push_back(options[k][state[k] - 1]);
        }
      }
      const Strategy eq = solver.solve_equality(in.train, in.track, in.windows, sig, kd);
      if (eq.ok() && windows_met(eq, in.windows, 1e-6)) {
        ++feasible_sets;
        cheapest = std::min(cheapest, eq.energy);
        EXPECT_GE(eq.energy, best.energy * (1.0 - 1e-10)) << "instance " << i;
      }
      int k = 0;
      while (k < m && ++state[k] > static_cast<int>(options[k].size())) state[k++] = 0;
      if (k == m) break;
    }
    EXPECT_CLOSE(best.energy, cheapest, 1e-10) << "instance " << i;
    ++checked;
  }
  std::printf("[ enumeration ] %d instances, %d feasible active sets\n", checked, feasible_sets);
  EXPECT_GE(checked, 15);
}

// ---- sensitivities -------------------------------------------------------------------------

double energy_with(const Instance& in, const TimeWindows& w) {
  const Strategy st = SingleTrainSolver().solve(in.train, in.track, w);
  EXPECT_TRUE(st.ok()) << st.message;
  return st.energy;
}

bool check_sensitivities(const Instance& in) {
  const Strategy st = SingleTrainSolver().solve(in.train, in.track, in.windows);
  if (!st.ok()) return false;
  const double h = 1e-3;  // seconds
  auto central = [&](auto perturb) {
    TimeWindows up = in.windows, dn = in.windows;
    perturb(up, h);
    perturb(dn, -h);
    return (energy_with(in, up) - energy_with(in, dn)) / (2 * h);
  };
  for (size_t i = 0; i < st.active.size(); ++i) {
    const int j = st.active[i];
    const bool latest = st.active_bound[i] == BoundKind::kLatest;
    const double fd = central([&](TimeWindows& w, double d) {
      (latest ? w.latest_s[j] : w.earliest_s[j]) += d;
    });
    const double an = latest ? st.d_energy_d_latest[j] : st.d_energy_d_earliest[j];
    // Each energy is converged to ~1e-11 relative, so a difference quotient over 2 ms
    // carries up to ~1e-6 J/kg/s of noise on top of its O(h^2) error.
    EXPECT_CLOSE(an, fd, 1e-5, 1e-6) << "signal " << j;
    EXPECT_TRUE(latest ? an <= 0.0 : an >= 0.0);
  }
  EXPECT_CLOSE(st.d_energy_d_arrive, central([](TimeWindows& w, double d) { w.arrive_s += d; }),
               1e-5, 1e-6);
  EXPECT_CLOSE(st.d_energy_d_depart, central([](TimeWindows& w, double d) { w.depart_s += d; }),
               1e-5, 1e-6);
  return true;
}

TEST(SingleTrainSolver, SensitivitiesMatchFiniteDifferencesOnSeed) {
  std::vector<double> s(kSeedTimes.begin(), kSeedTimes.begin() + 5);
  EXPECT_TRUE(check_sensitivities(Instance{seed_train(), kSeedTrack, TimeWindows::leader(s), "l"}));
  EXPECT_TRUE(
      check_sensitivities(Instance{seed_train(), kSeedTrack, TimeWindows::follower(kSeedTimes), "f"}));
}

TEST(SingleTrainSolver, SensitivitiesMatchFiniteDifferencesOnRandomInstances) {
  std::mt19937_64 rng(99);
  int checked = 0;
  for (int i = 0; i < 30; ++i) {
    const Instance in = random_instance(rng, i);
    SCOPED_TRACE("instance " + std::to_string(i));
    checked += check_sensitivities(in) ? 1 : 0;
  }
  EXPECT_GE(checked, 24);
}

// As the journey time shrinks past the point where the hold vanishes, the strategy moves
// from power-hold-coast-brake to power-coast-brake with energy and its slope continuous.
TEST(SingleTrainSolver, HoldVanishesContinuously) {
  const Train tr = seed_train();
  const Track tk{{0.0, 20000.0}};
  const double t_min = fastest_run(PhaseIntegrals(tr), tk).journey_time_s();
  double prev_e = 0.0, prev_d = 0.0, prev_t = 0.0;
  int with_hold = 0, without_hold = 0;
  for (int k = 0; k <= 120; ++k) {
    const double t = t_min * (2.5 - 1.497 * k / 120.0);
    const TimeWindows w = TimeWindows::unconstrained(1, 0, t);
    const Strategy st = SingleTrainSolver().solve(tr, tk, w);
    ASSERT_TRUE(st.ok()) << "T = " << t << ": " << st.message;
    ++(st.blocks[0].has_hold ? with_hold : without_hold);
    // Too short a time for a hold: power, coast, brake (the peak shape).
    EXPECT_STREQ(st.blocks[0].shape, st.blocks[0].has_hold ? "tangent" : "peak");
    if (k > 0) {
      // J(T) is decreasing and convex, so each secant slope lies between the reported
      // derivatives at its ends; a jump of dJ/dT where the hold vanishes would break this.
      EXPECT_GT(st.energy, prev_e);
      const double secant = (st.energy - prev_e) / (t - prev_t);
      EXPECT_LE(st.d_energy_d_arrive, secant * (1 - 1e-9)) << t;
      EXPECT_GE(prev_d, secant * (1 + 1e-9)) << t;
    }
    expect_forward_agrees(tr, tk, w, st);
    prev_e = st.energy;
    prev_d = st.d_energy_d_arrive;
    prev_t = t;
  }
  EXPECT_GT(with_hold, 5);
  EXPECT_GT(without_hold, 5);
}

// A warm start changes the work, not the answer: on windows moved from the seed's, in both
// directions and far enough to change the active set, warm and cold solves agree.
TEST(SingleTrainSolver, WarmStartGivesTheColdAnswer) {
  const Train tr = seed_train();
  const SingleTrainSolver solver;
  std::vector<double> base(kSeedTimes.begin(), kSeedTimes.begin() + 5);
  const Strategy first = solver.solve(tr, kSeedTrack, TimeWindows::leader(base));
  ASSERT_TRUE(first.ok());
  int changed_active = 0;
  for (double shift : {-300.0, -30.0, -1.0, 0.5, 20.0, 400.0, 900.0}) {
    std::vector<double> s = base;
    s[2] += shift;
    s[1] += 0.3 * shift;
    const TimeWindows w = TimeWindows::leader(s);
    const Strategy cold = solver.solve(tr, kSeedTrack, w);
    const Strategy warm = solver.solve(tr, kSeedTrack, w, first.warm_start);
    ASSERT_EQ(cold.status, warm.status) << shift;
    if (!cold.ok()) continue;
    EXPECT_CLOSE(warm.energy, cold.energy, 1e-11) << shift;
    EXPECT_EQ(warm.active, cold.active) << shift;
    for (size_t j = 0; j < cold.signal_times_s.size(); ++j)
      EXPECT_CLOSE(warm.signal_times_s[j], cold.signal_times_s[j], 1e-10) << shift;
    changed_active += cold.active != first.active ? 1 : 0;
  }
  EXPECT_GT(changed_active, 0);
}

// A warm start carries its train's closed forms (built once per train, not per solve): one
// handed to another train must not lend it them. A 10 % stronger train from the seed
// train's warm start gets its own cold answer, not the seed train's energy.
TEST(SingleTrainSolver, WarmStartOfAnotherTrainKeepsItsOwnClosedForms) {
  const Train tr = seed_train();
  Train stronger = tr;
  stronger.power_w_per_kg *= 1.1;
  const SingleTrainSolver solver;
  const TimeWindows w =
      TimeWindows::leader(std::vector<double>(kSeedTimes.begin(), kSeedTimes.begin() + 5));
  const Strategy first = solver.solve(tr, kSeedTrack, w);
  ASSERT_TRUE(first.ok());
  const Strategy cold = solver.solve(stronger, kSeedTrack, w);
  const Strategy warm = solver.solve(stronger, kSeedTrack, w, first.warm_start);
  ASSERT_TRUE(cold.ok() && warm.ok()) << cold.message << " / " << warm.message;
  EXPECT_CLOSE(warm.energy, cold.energy, 1e-11);
  EXPECT_GT(std::abs(cold.energy - first.energy), 1e-6 * first.energy);
  // And back: the stronger train's warm start on the seed train.
  const Strategy back = solver.solve(tr, kSeedTrack, w, warm.warm_start);
  ASSERT_TRUE(back.ok()) << back.message;
  EXPECT_CLOSE(back.energy, first.energy, 1e-11);
  // Nor its fastest run: a journey time between the two trains' minima is infeasible for
  // the seed train, with the seed train's own shortfall, whatever the warm start.
  const FastestRun slow = fastest_run(PhaseIntegrals(tr), kSeedTrack);
  const FastestRun quick = fastest_run(PhaseIntegrals(stronger), kSeedTrack);
  ASSERT_LT(quick.journey_time_s(), slow.journey_time_s() - 10.0);
  const double journey_s = 0.5 * (quick.journey_time_s() + slow.journey_time_s());
  const TimeWindows tight = TimeWindows::unconstrained(4, 0.0, journey_s);
  const Strategy from_quick = solver.solve(stronger, kSeedTrack, tight);
  ASSERT_TRUE(from_quick.ok()) << from_quick.message;
  const Strategy infeasible = solver.solve(tr, kSeedTrack, tight, from_quick.warm_start);
  EXPECT_EQ(infeasible.status, SolveStatus::kInfeasible) << infeasible.message;
  EXPECT_CLOSE(infeasible.violation.seconds, slow.journey_time_s() - journey_s, 1e-6);
}

// A warm start carries its blocks' trajectories for the first Newton residual: on another
// line with as many sections (other lengths, or the same sections in reverse order), the
// warm solve still gets that line's cold answer.
TEST(SingleTrainSolver, WarmStartOfAnotherLineGivesItsColdAnswer) {
  const Train tr = seed_train();
  const SingleTrainSolver solver;
  const TimeWindows w =
      TimeWindows::leader(std::vector<double>(kSeedTimes.begin(), kSeedTimes.begin() + 5));
  const Strategy first = solver.solve(tr, kSeedTrack, w);
  ASSERT_TRUE(first.ok());
  Track longer = kSeedTrack, reversed = kSeedTrack;
  longer.signals_m[2] += 3000.0;
  longer.signals_m[3] += 2000.0;
  for (size_t j = 0; j < reversed.signals_m.size(); ++j)
    reversed.signals_m[j] = kSeedTrack.signals_m.back() - kSeedTrack.signals_m[kSeedTrack.signals_m.size() - 1 - j];
  for (const Track& line : {longer, reversed}) {
    const Strategy cold = solver.solve(tr, line, w);
    const Strategy warm = solver.solve(tr, line, w, first.warm_start);
    ASSERT_TRUE(cold.ok() && warm.ok()) << cold.message << " / " << warm.message;
    EXPECT_CLOSE(warm.energy, cold.energy, 1e-11);
    EXPECT_EQ(warm.active, cold.active);
  }
  EXPECT_GT(std::abs(solver.solve(tr, longer, w).energy - first.energy), 1e-6 * first.energy);
}

// A latest time so early that the rest of the run has more time than any run without a stop
// can use: the optimum comes to rest at x_n early and waits there (the limit of runs that
// crawl the last metres at a vanishing speed). Checked independently: the forward
// integration of the controls, the same problem with the arrival moved to where the motion
// ends (a wait is worth nothing, so the energy is the same and the run has no wait), the
// sensitivities by finite differences, and continuity into the range where no wait is needed.
TEST(SingleTrainSolver, LeaderPushedAheadComesToRestEarlyAndWaits) {
  const Train tr = seed_train();
  const SingleTrainSolver solver;
  auto windows = [](double s3, double arrive) {
    return TimeWindows::leader({0, 1200, 3838.466, s3, arrive});
  };
  const TimeWindows w = windows(4754.114, 7200);
  const Strategy st = solver.solve(tr, kSeedTrack, w);
  ASSERT_TRUE(st.ok()) << st.message;
  ASSERT_EQ(std::string(st.blocks.back().shape), "wait_end");
  ASSERT_EQ(st.phases.back().kind, PhaseKind::kWait);
  const double wait_s = st.phases.back().t_end_s - st.phases.back().t_start_s;
  EXPECT_GT(wait_s, 1.0);
  EXPECT_EQ(st.phases.back().x_start_m, kSeedTrack.signals_m.back());
  expect_forward_agrees(tr, kSeedTrack, w, st);
  EXPECT_TRUE(check_sensitivities(Instance{tr, kSeedTrack, w, "wait_end"}));
  EXPECT_EQ(st.d_energy_d_arrive, 0.0);

  // Arriving when the motion ends: same energy, no wait (a wait of no length is no phase).
  const Strategy moved = solver.solve(tr, kSeedTrack, windows(4754.114, 7200 - wait_s));
  ASSERT_TRUE(moved.ok()) << moved.message;
  EXPECT_NE(moved.phases.back().kind, PhaseKind::kWait);
  EXPECT_CLOSE(moved.energy, st.energy, 1e-9);

  // As the window loosens the wait becomes a crawl (a hold at a speed rising from zero, for
  // as long as the wait lasted): J and dJ/ds_3 are continuous across the switch. Bisection
  // to 1e-4 s: within about a microsecond of the switch the crawl's speed is below 1e-7 m/s
  // and the solver may report not_converged (README, known limitations).
  double lo = 4754.114, hi = 4754.114 + 2.0 * wait_s;
  ASSERT_NE(std::string(solver.solve(tr, kSeedTrack, windows(hi, 7200)).blocks.back().shape),
            "wait_end");
  for (int it = 0; it < 24; ++it) {
    const double mid = 0.5 * (lo + hi);
    const Strategy m = solver.solve(tr, kSeedTrack, windows(mid, 7200));
    ASSERT_TRUE(m.ok()) << mid << ": " << m.message;
    (std::string(m.blocks.back().shape) == "wait_end" ? lo : hi) = mid;
  }
  const Strategy waits = solver.solve(tr, kSeedTrack, windows(lo - 1e-3, 7200));
  const Strategy crawls = solver.solve(tr, kSeedTrack, windows(hi + 1e-3, 7200));
  ASSERT_TRUE(waits.ok() && crawls.ok());
  EXPECT_EQ(std::string(crawls.blocks.back().shape), "tangent");
  const double slope_wait = waits.d_energy_d_latest[3], slope_crawl = crawls.d_energy_d_latest[3];
  EXPECT_CLOSE(slope_wait, slope_crawl, 1e-3);
  // The energy difference is the slope times the step (to second order in the step).
  EXPECT_CLOSE(crawls.energy - waits.energy, slope_wait * (hi - lo + 2e-3), 1e-3, 1e-9);
}

// A latest time 3 s above the fastest run at a signal only 1.5 km before the end: the train
// passes it too fast to stop in 1.5 km by coasting, so it brakes into the signal (the block's
// line crosses zero above the signal speed), brakes on to rest at x_n and waits there.
TEST(SingleTrainSolver, LeaderPushedAheadNearTheEndBrakesIntoTheSignal) {
  const Train tr = seed_train();
  const Track track{{0.0, 20000.0, 84000.0, 132000.0, 133500.0}};
  const FastestRun fr = fastest_run(PhaseIntegrals(tr), track);
  TimeWindows w = TimeWindows::unconstrained(4, 0.0, 7200.0);
  w.latest_s[3] = fr.signal_times_s[3] + 3.0;
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  bool brakes_into_x3 = false;
  for (const Phase& ph : st.phases) {
    if (ph.kind == PhaseKind::kBrake && ph.x_end_m == track.signals_m[3] && ph.v_end_mps > 1.0)
      brakes_into_x3 = true;
  }
  EXPECT_TRUE(brakes_into_x3);
  EXPECT_EQ(std::string(st.blocks.back().shape), "wait_end");
  EXPECT_CLOSE(st.signal_times_s[3], w.latest_s[3], 1e-12);
  // Braking from the speed at x_3 stops exactly at x_4 (checked by its own closed form).
  EXPECT_CLOSE(PhaseIntegrals(tr).brake(st.signal_speeds_mps[3], 0.0).distance_m, 1500.0, 1e-9);
  expect_forward_agrees(tr, track, w, st);
  EXPECT_TRUE(check_sensitivities(Instance{tr, track, w, "brake_into_signal"}));
}

// A latest time j inside a zero-price tail is met (exactly, when pinned) and costs nothing:
// zero sensitivity, and the same energy as without it, whose optimum passes x_j too late.
// Then forward integration and finite differences, as for every strategy.
void expect_free_window(const Train& tr, const Track& track, const TimeWindows& w,
                        const Strategy& st, int j, bool pinned = true) {
  if (pinned) {
    EXPECT_CLOSE(st.signal_times_s[j], w.latest_s[j], 1e-12);
  } else {
    EXPECT_TRUE(windows_met(st, w, 1e-6));
  }
  EXPECT_EQ(st.d_energy_d_latest[j], 0.0);
  TimeWindows without = w;
  without.latest_s[j] = TimeWindows::kNone;
  const Strategy free_tail = SingleTrainSolver().solve(tr, track, without);
  ASSERT_TRUE(free_tail.ok()) << free_tail.message;
  EXPECT_GT(free_tail.signal_times_s[j], w.latest_s[j] + 1.0);
  EXPECT_CLOSE(st.energy, free_tail.energy, 1e-12);
  expect_forward_agrees(tr, track, w, st);
  EXPECT_TRUE(check_sensitivities(Instance{tr, track, w, "zero_price_tail"}));
}

// A leader that must hurry to x_2 and then has far more time than it can use: from x_2 on
// the price of time is zero and any run without traction is optimal, but a latest time at
// x_3 must still be met. The tail splits into zero-price blocks (brake, coast into x_3;
// brake, coast, brake to rest) whose windows cost nothing. Checked independently: the same
// energy without the window at x_3 (whose optimum then passes x_3 too late), zero
// sensitivity to it, forward integration, and finite differences. It was the 4-section
// line of the inner benchmark, which no shape could solve before.
TEST(SingleTrainSolver, LatestTimesInsideAZeroPriceTailCostNothing) {
  const Train tr{3.0, 0.3, 6.75e-3, 1e-4, 5e-5};
  const Track track{{0.0, 2678.3224348933095, 4859.0670516728842, 7250.4429961796704,
                     8843.9077958292237}};
  TimeWindows w = TimeWindows::unconstrained(4, 0.0, 514.89145359923077);
  w.latest_s[1] = 146.30909562830354;
  w.latest_s[2] = 240.73283695050222;
  w.latest_s[3] = 371.39114096163775;
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  ASSERT_EQ(st.blocks.size(), 3u);
  EXPECT_EQ(std::string(st.blocks[1].shape), "zero_price");
  EXPECT_EQ(std::string(st.blocks[2].shape), "zero_price");
  EXPECT_CLOSE(st.signal_times_s[2], w.latest_s[2], 1e-12);
  EXPECT_LT(st.d_energy_d_latest[2], 0.0);
  for (const Phase& ph : st.phases) {
    if (ph.x_start_m >= track.signals_m[2]) {
      EXPECT_NE(ph.kind, PhaseKind::kPower);
    }
  }
  expect_free_window(tr, track, w, st, 3);
}

// The same with the tail ending in a wait: pushed ahead at x_3 and x_4, 2 km before the end
// of a journey with 3500 s more than the fastest, the leader comes to rest at x_5 early.
TEST(SingleTrainSolver, ZeroPriceTailCanEndInAWait) {
  const Train tr = seed_train();
  const Track track{{0.0, 20000.0, 84000.0, 132000.0, 133000.0, 134000.0}};
  const FastestRun fr = fastest_run(PhaseIntegrals(tr), track);
  TimeWindows w = TimeWindows::unconstrained(5, 0.0, 7200.0);
  w.latest_s[3] = fr.signal_times_s[3] + 30.0;
  w.latest_s[4] = fr.signal_times_s[4] + 50.0;
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  ASSERT_EQ(st.blocks.size(), 3u);
  EXPECT_EQ(std::string(st.blocks[1].shape), "zero_price");
  EXPECT_EQ(std::string(st.blocks[2].shape), "wait_end");
  EXPECT_EQ(st.phases.back().kind, PhaseKind::kWait);
  expect_free_window(tr, track, w, st, 4);
}

// A zero-price tail whose last stretch must end slowly: pushed ahead at x_8 and at x_14,
// 2.6 km before the end, the leader (r2 = 0) must pass x_14 no later than its latest time
// and still stop at x_15. Braking first in the tail's first block would arrive at x_14 too
// fast to stop; the block coasts first and brakes into x_14 (the slowest arrival for its
// time). Random instance 27 of seed 1 of the test above, inactive windows removed; before,
// neither it nor any of its 28 variants with a window moved by 1 ms or 0.1 s solved.
TEST(SingleTrainSolver, ZeroPriceTailBlockCanBrakeLate) {
  const Train tr{2.9817484692449354, 0.25672835330366994, 0.0025117402981883231,
                 2.0545963488294028e-05, 0.0};
  const Track track{{0, 1490.3071771262421, 3064.9053247634233, 5184.1031213581136,
                     7427.7955487248091, 11234.40988420945, 12321.572193835966,
                     13361.353808874397, 16965.949784465174, 18928.561578389876,
                     22839.119308043781, 25460.606691790719, 26277.671399556457,
                     27167.2956677361, 30631.338068922076, 33243.624497278113}};
  TimeWindows w = TimeWindows::unconstrained(15, 76.677879740146409, 1438.7362327522646);
  w.latest_s[8] = 571.21569018374998;
  w.latest_s[14] = 926.19070474386376;
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  ASSERT_EQ(st.blocks.size(), 3u);
  EXPECT_EQ(std::string(st.blocks[1].shape), "zero_price_late");
  EXPECT_CLOSE(st.signal_times_s[8], w.latest_s[8], 1e-12);
  EXPECT_LT(st.d_energy_d_latest[8], 0.0);
  expect_free_window(tr, track, w, st, 14);
}

// A leader pushed ahead at x_19 and at x_28, 0.8 km before the end: past x_19 the price of
// time is zero, and the run drawn first for that stretch (brake, coast, brake) passes x_28
// 90 s late. Pinning x_28 then needs a stop the tail cannot make; the run that passes every
// signal earliest (coast, brake to rest at x_n, wait there) meets x_28 with time to spare
// at the same cost. The IPOPT reference (`ttsep reference`, K = 20/km) agrees on x_19 alone
// being active, at 2234.734 J/kg against the exact 2234.712. Random instance 69 of the test
// above, its windows other than x_19 and x_28 removed; all 60 variants of the full instance
// with a window moved by 1 ms or 0.1 s solve too.
TEST(SingleTrainSolver, ZeroPriceFinalBlockCanPassItsSignalsEarly) {
  const Train tr{3.3623188697886643, 0.26011769048921651, 0.0049060743146706106,
                 0.00023453980718329573, 0.0};
  const Track track{{0, 1889.2397194559069, 4303.3377879600494, 6302.1993403190318,
                     8321.6600970936379, 10099.396503594449, 13494.260843218872,
                     14753.553404823371, 16783.750331918854, 20115.6891809636,
                     23409.221570097536, 25453.053018420524, 27888.903620757264,
                     29624.881299682787, 31085.989028585871, 32785.366066010334,
                     34785.092290141358, 37673.510285076649, 38802.483148047409,
                     39981.324795830536, 42569.09172172477, 45172.118168902183,
                     46199.55333539447, 49886.47342649629, 52593.968844258372,
                     56486.011302506093, 58494.457553192631, 59380.931725023154,
                     60374.959276673064, 61187.921281694071}};
  TimeWindows w = TimeWindows::unconstrained(29, 61.58523944186225, 1671.795752690193);
  w.latest_s[19] = 939.21910631285368;
  w.latest_s[28] = 1502.6933662140123;
  const SingleTrainSolver solver;
  const Strategy st = solver.solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_TRUE(windows_met(st, w, 1e-6));
  EXPECT_CLOSE(st.signal_times_s[19], w.latest_s[19], 1e-12);
  EXPECT_LT(st.signal_times_s[28], w.latest_s[28] - 10.0);
  EXPECT_EQ(std::string(st.blocks.back().shape), "wait_end_late");
  EXPECT_EQ(st.phases.back().kind, PhaseKind::kWait);
  expect_free_window(tr, track, w, st, 28, /*pinned=*/false);
}

// A follower held back until late on a long line powers through its last earliest time
// (x_24) at 2e-7 below its top speed (relative), where a power arc's costate ~ 1 / (P - phi(u))
// must come from the exact gap to the top speed: from the rounded u it carries an error of
// ~1e-9 and the continuity residual stalled above the tolerance. Random instance 52 of the
// test above, with its inactive windows removed.
TEST(SingleTrainSolver, EarliestTimePassedAtTopSpeedIsResolved) {
  const Train tr{1.2895787612660825, 0.6842828312761372, 0.0086575387936397089,
                 0.00024791933392209541, 0.00010288122274119094};
  const Track track{{0, 1598.3200777281147, 3022.5352734435801, 40096.366261237716,
                     47996.667748823522, 87343.757926912949, 97538.753962500254,
                     120655.30449144906, 151938.49496386232, 159310.78969935392,
                     174695.98345011772, 186687.11303045871, 211999.41943099126,
                     236600.85849672384, 243242.66814790209, 274887.14434314246,
                     310842.0030721933, 330799.22979443695, 332380.56387023482,
                     340263.62421794416, 345213.71943832841, 347226.97581102507,
                     387103.27034781373, 425281.67100535886, 440358.44607804064,
                     447670.95367462654}};
  TimeWindows w = TimeWindows::unconstrained(25, 62.374221980573871, 22240.400870146779);
  w.earliest_s[6] = 5613.9674781604235;
  w.earliest_s[22] = 19361.658376199986;
  w.earliest_s[24] = 21864.004871480731;
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_TRUE(windows_met(st, w, 1e-6));
  EXPECT_EQ(st.active, (std::vector<int>{6, 22, 24}));
  EXPECT_GT(st.signal_speeds_mps[24], tr.top_speed_mps() * (1.0 - 1e-6));
  expect_forward_agrees(tr, track, w, st);
}

// A leader pushed ahead at x_10 (3.8 s above its fastest run) and x_11 near the end: past
// x_10 the price of time is zero (any run without traction is optimal) but the zero-price
// run drawn first passes x_11 1.8 s late. The window is met at no cost, by splitting that
// block into two zero-price blocks (multiplier 0) or by the run that passes x_11 earliest;
// the energy is that of the run without the window at x_11. Before, the split had no shape
// for a zero-price block that is not final, and the solver gave up. Random instance 132 of
// the test above.
TEST(SingleTrainSolver, LatestTimeInsideAZeroPriceRunIsMetAtNoCost) {
  const Train tr{3.276774569058599, 0.21517352533425416, 0.0069588925533085747,
                 3.3066849577419413e-05, 3.5127055350348434e-05};
  const Track track{{0, 3182.18308431373, 5165.1959794990689, 7457.3549759114494,
                     9011.851080180706, 10828.853295669562, 12773.380206636131,
                     13642.700453463318, 17416.851028066965, 19291.481253121758,
                     21841.210690191187, 23833.355767512792, 26370.440136947895}};
  TimeWindows w = TimeWindows::unconstrained(12, 65.036584175890695, 931.81540257407448);
  w.latest_s[9] = 650.8066915300202;
  w.latest_s[10] = 713.95838322779059;
  w.latest_s[11] = 776.9883196985254;
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_TRUE(windows_met(st, w, 1e-6));
  // Any run without traction is optimal past x_10; the one returned may split the block
  // at x_11 or pass x_11 early (coast, brake to rest, wait at x_n): zero price either way.
  EXPECT_EQ(st.blocks.back().mu, 0.0);
  for (const Phase& ph : st.phases) {
    if (ph.x_start_m >= track.signals_m[10]) {
      EXPECT_NE(ph.kind, PhaseKind::kPower);
    }
  }
  expect_free_window(tr, track, w, st, 11, /*pinned=*/false);
}

// The same with a wait at x_n: past x_19 the leader has more time than a run without a stop
// can use, so it comes to rest at x_n and waits, on the zero line; the wait drawn first
// passes x_20 too late. Splitting it into a zero-price block and the wait meets x_20 at no
// cost. Random instance 66 of seed 1 of the test above, inactive windows removed.
TEST(SingleTrainSolver, LatestTimeBeforeAWaitAtTheEndIsMetAtNoCost) {
  const Train tr{1.1363536531110932, 0.7532008552831686, 0.0074280692080536566,
                 8.4988417882864752e-05, 8.2822763297076221e-05};
  const Track track{{0, 1462.3963284370898, 3460.0089842942029, 6092.2646959147432,
                     7313.7353383574555, 10934.648122321349, 11811.326660375329,
                     14539.609487986465, 17340.24347647269, 18628.621181584353,
                     21450.394965298812, 24930.116288458747, 27907.827958819838,
                     31262.685489085456, 34067.885235079222, 35092.957975456884,
                     38000.249423475194, 41117.586395791637, 44689.034149349085,
                     46960.129494776469, 50083.620662837217, 52816.297048056753}};
  TimeWindows w = TimeWindows::unconstrained(21, 55.139364490040222, 3719.9347775406159);
  w.latest_s[19] = 2307.3989092828433;
  w.latest_s[20] = 2579.5322237335049;
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_TRUE(windows_met(st, w, 1e-6));
  ASSERT_EQ(st.blocks.size(), 3u);
  EXPECT_EQ(std::string(st.blocks[1].shape), "zero_price");
  // Either wait at x_n (braking first, or coasting first and braking to rest): both are
  // runs without traction, of equal cost (checked below).
  const std::string wait = st.blocks[2].shape;
  EXPECT_TRUE(wait == "wait_end" || wait == "wait_end_late") << wait;
  expect_free_window(tr, track, w, st, 20);
}

// A follower held back at x_1 until 2050 s after its fastest time must then run nearly its
// fastest over 170 km: its power arc ends within e^-54 (5e-24) of its top speed, a gap
// resolved only by its logarithm ln v_top - xi (a double speed resolves 1e-16, xi = 37).
// With gaps held as doubles the power arc's length saturated near xi = 36, the tangent
// family's time tended to a limit above the pinned one, and the solver gave up. Random
// instance 211 of the test above, inactive windows removed.
TEST(SingleTrainSolver, LongRunWithinAHairOfTopSpeedAfterAnEarliestTime) {
  const Train tr{0.88538846978810404, 0.33936126807608086, 0.0078001480633960616,
                 0.00014656234483212684, 9.1379311305568055e-05};
  const Track track{{0, 28619.221709386551, 52104.065517246214, 83633.440141505824,
                     113325.6629233188, 133224.96341158537, 161879.15994247075,
                     185439.32004763788, 198339.5785224172}};
  TimeWindows w = TimeWindows::unconstrained(8, 65.770254661234418, 12477.95972530421);
  w.earliest_s[1] = 3698.8043593987627;
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_TRUE(windows_met(st, w, 1e-6));
  EXPECT_EQ(st.active, std::vector<int>{1});
  EXPECT_EQ(std::string(st.blocks.back().shape), "peak");
  EXPECT_EQ(st.signal_speeds_mps[7], tr.top_speed_mps());  // to the last bit
  expect_forward_agrees(tr, track, w, st);
  EXPECT_TRUE(check_sensitivities(Instance{tr, track, w, "top_speed_run"}));
}

// The same kind of follower on a 694 km line, with a second earliest time at x_11 that the
// train passes powering within e^-35 of its top speed. Splitting the power arc there left a
// costate u (P - L) / (P - phi(u)) ~ 1e16 u on both sides: its rounding (eps P / (P - phi))
// was 1e12 times the tolerance of the continuity residual until that residual was measured
// against it. Random instance 64 of the test above, inactive windows removed.
TEST(SingleTrainSolver, EarliestTimeOnAPowerArcAtTopSpeed) {
  const Train tr{0.50229481957932176, 0.44005698934310722, 0.010082374405508077,
                 0.00026893590930280247, 3.2152692078543427e-05};
  const Track track{{0, 31341.109828725675, 44935.370395434045, 51291.30065767029,
                     87980.405749459955, 118106.46652383124, 151135.30205719837,
                     165797.39218531788, 183249.45875634582, 197687.61517917374,
                     226466.71405094344, 245373.38796496205, 256014.4915145094,
                     261680.5086936912, 300929.06764853495, 331366.25759397587,
                     368790.5274830648, 393551.70262477273, 432862.22029773,
                     449020.04723457189, 470248.38428771036, 492174.33049362944,
                     494258.92893431819, 501928.93338180881, 537661.57806280721,
                     570073.23377952771, 578727.72457986348, 607797.63716364792,
                     641590.44696081057, 671434.6081580359, 693970.19709252927}};
  TimeWindows w = TimeWindows::unconstrained(30, 33.816576196855038, 37809.268226845554);
  w.earliest_s[1] = 2610.5618471182365;
  w.earliest_s[11] = 13999.077099744578;
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_TRUE(windows_met(st, w, 1e-6));
  EXPECT_EQ(st.active, (std::vector<int>{1, 11}));
  EXPECT_EQ(std::string(st.blocks[1].shape), "pure");  // one power arc from x_1 to x_11
  expect_forward_agrees(tr, track, w, st);
  EXPECT_TRUE(check_sensitivities(Instance{tr, track, w, "top_speed_pin"}));
}

// A follower on three short sections whose active set is reached only by a long
// continuation (3767 Newton iterations): the work budget must not cut it short. Found by an
// outer search on a random short-section line, where the budget made every evaluation fail.
TEST(SingleTrainSolver, LongContinuationOnAShortLineIsNotCutShort) {
  const Train tr{1.5871022632778893, 0.66966078121500749, 0.0057167925307346707,
                 0.00017464145593329352, 5.2183345624107491e-05};
  const Track track{{0.0, 1127.5615940061477, 2644.3271432041497, 3460.6718429116786}};
  TimeWindows w = TimeWindows::unconstrained(3, 105.1887086207087, 352.29572913047548);
  w.earliest_s[1] = 213.48631728650903;
  w.earliest_s[2] = 296.23819975087741;
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_TRUE(windows_met(st, w, 1e-6));
  expect_forward_agrees(tr, track, w, st);
}

// The mirror image: a follower held back so hard at its first signal that it cannot use the
// time by running; the optimum waits at x_0 and then powers through (the tangent family's
// limit as its hold speed goes to zero). Checked the same ways as above. The first section
// is short (2 km): on the seed's 20 km a crawl at a few m/s absorbs any time allowed.
TEST(SingleTrainSolver, FollowerHeldBackWaitsAtTheStart) {
  const Train tr = seed_train();
  const SingleTrainSolver solver;
  const Track track{{0.0, 2000.0, 84000.0, 132000.0, 144000.0}};
  const FastestRun fr = fastest_run(PhaseIntegrals(tr), track);
  const double depart = 1200.0, arrive = 8400.0;
  // The rest of the run after x_1 gets only 30 s more than its fastest time.
  const double rest_fastest = fr.journey_time_s() - fr.signal_times_s[1];
  auto windows = [&](double lo1, double dep) {
    TimeWindows w = TimeWindows::unconstrained(4, dep, arrive);
    w.earliest_s[1] = lo1;
    return w;
  };
  const double lo1 = arrive - rest_fastest - 30.0;
  const TimeWindows w = windows(lo1, depart);
  const Strategy st = solver.solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  ASSERT_EQ(std::string(st.blocks.front().shape), "wait_start");
  ASSERT_EQ(st.phases.front().kind, PhaseKind::kWait);
  const double wait_s = st.phases.front().t_end_s - st.phases.front().t_start_s;
  EXPECT_GT(wait_s, 1.0);
  expect_forward_agrees(tr, track, w, st);
  EXPECT_TRUE(check_sensitivities(Instance{tr, track, w, "wait_start"}));
  EXPECT_EQ(st.d_energy_d_depart, 0.0);

  // Departing when the wait ends: same energy, no wait.
  const Strategy later = solver.solve(tr, track, windows(lo1, depart + wait_s));
  ASSERT_TRUE(later.ok()) << later.message;
  EXPECT_NE(later.phases.front().kind, PhaseKind::kWait);
  EXPECT_CLOSE(later.energy, st.energy, 1e-9);

  // Continuity into the range where the first block crawls instead of waiting.
  double lo = depart + fr.signal_times_s[1], hi = lo1;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    const Strategy m = solver.solve(tr, track, windows(mid, depart));
    ASSERT_TRUE(m.ok()) << mid << ": " << m.message;
    (std::string(m.blocks.front().shape) == "wait_start" ? hi : lo) = mid;
  }
  const double e_run = solver.solve(tr, track, windows(lo - 1e-3, depart)).energy;
  const double e_wait = solver.solve(tr, track, windows(hi + 1e-3, depart)).energy;
  EXPECT_CLOSE(e_wait, e_run, 1e-6);
}

// Extreme but valid inputs (weak and strong trains, r2 = 0, sections from 50 m to 100 km,
// windows anywhere between the fastest and the slowest runs, journeys from just above the
// minimum): the solver never throws, and whatever it answers is consistent: numbers only
// with `optimal`, all finite, times increasing, every window met.
TEST(SingleTrainSolver, ExtremeInputsNeverThrowAndNeverLie) {
  std::mt19937_64 rng(31337);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int optimal = 0;
  for (int i = 0; i < 300; ++i) {
    Train tr;
    tr.power_w_per_kg = std::pow(10.0, -1.0 + 2.0 * u01(rng));
    tr.brake_mps2 = std::pow(10.0, -1.5 + 1.5 * u01(rng));
    tr.r0_mps2 = u01(rng) < 0.1 ? 0.0 : 1e-3 + 2e-2 * u01(rng);
    tr.r1_per_s = u01(rng) < 0.3 ? 0.0 : 1e-3 * u01(rng);
    tr.r2_per_m = u01(rng) < 0.3 ? 0.0 : 2e-4 * u01(rng);
    if (tr.r1_per_s + tr.r2_per_m == 0.0) tr.r2_per_m = 1e-5;
    Track tk{{0.0}};
    const int n = 1 + static_cast<int>(u01(rng) * 12);
    for (int j = 0; j < n; ++j) tk.signals_m.push_back(tk.signals_m.back() + std::pow(10.0, 1.7 + 3.3 * u01(rng)));
    const FastestRun fr = fastest_run(PhaseIntegrals(tr), tk);
    const double total = fr.journey_time_s() * (1.0 + std::pow(10.0, -4.0 + 4.0 * u01(rng)));
    TimeWindows w = TimeWindows::unconstrained(n, 0.0, total);
    for (int j = 1; j < n; ++j) {
      const double fast = fr.signal_times_s[j];
      const double slow = total - (fr.journey_time_s() - fr.signal_times_s[j]);
      const double t = fast + u01(rng) * (slow - fast);
      if (u01(rng) < 0.4) w.latest_s[j] = t;
      if (u01(rng) < 0.3) w.earliest_s[j] = std::min(t, w.latest_s[j]) - 10.0 * u01(rng);
    }
    Strategy st;
    ASSERT_NO_THROW(st = SingleTrainSolver().solve(tr, tk, w)) << "instance " << i;
    if (!st.ok()) {
      EXPECT_TRUE(st.phases.empty()) << i;
      continue;
    }
    ++optimal;
    EXPECT_TRUE(std::isfinite(st.energy) && st.energy >= 0.0) << i;
    for (size_t j = 1; j < st.signal_times_s.size(); ++j) {
      EXPECT_GT(st.signal_times_s[j], st.signal_times_s[j - 1]) << i;
      EXPECT_TRUE(std::isfinite(st.signal_speeds_mps[j])) << i;
    }
    EXPECT_TRUE(windows_met(st, w, 1e-6)) << i;
  }
  std::printf("[ extreme ] %d of 300 optimal\n", optimal);
  EXPECT_GT(optimal, 100);
}

// ---- bad input -----------------------------------------------------------------------------

TEST(SingleTrainSolver, InfeasibleJourneyTimeIsReported) {
  const Train tr = seed_train();
  const FastestRun fr = fastest_run(PhaseIntegrals(tr), kSeedTrack);
  const Strategy st = SingleTrainSolver().solve(
      tr, kSeedTrack, TimeWindows::unconstrained(4, 0.0, fr.journey_time_s() - 10.0));
  EXPECT_EQ(st.status, SolveStatus::kInfeasible);
  EXPECT_EQ(st.violation.bound, BoundKind::kArrival);
  EXPECT_CLOSE(st.violation.seconds, 10.0, 1e-6);
  EXPECT_NE(st.message.find("journey time"), std::string::npos) << st.message;
}

TEST(SingleTrainSolver, InfeasibleWindowNamesSignalAndSeconds) {
  const Train tr = seed_train();
  const FastestRun fr = fastest_run(PhaseIntegrals(tr), kSeedTrack);
  TimeWindows w = TimeWindows::unconstrained(4, 0.0, 7200.0);
  w.latest_s[2] = fr.signal_times_s[2] - 25.0;
  const Strategy st = SingleTrainSolver().solve(tr, kSeedTrack, w);
  EXPECT_EQ(st.status, SolveStatus::kInfeasible);
  EXPECT_EQ(st.violation.signal, 2);
  EXPECT_EQ(st.violation.bound, BoundKind::kLatest);
  EXPECT_CLOSE(st.violation.seconds, 25.0, 1e-6);
  EXPECT_NE(st.message.find("signal 2"), std::string::npos) << st.message;

  TimeWindows f = TimeWindows::unconstrained(4, 1200.0, 8400.0);
  const double latest_possible = 8400.0 - (fr.journey_time_s() - fr.signal_times_s[3]);
  f.earliest_s[3] = latest_possible + 40.0;
  const Strategy sf = SingleTrainSolver().solve(tr, kSeedTrack, f);
  EXPECT_EQ(sf.status, SolveStatus::kInfeasible);
  EXPECT_EQ(sf.violation.signal, 3);
  EXPECT_EQ(sf.violation.bound, BoundKind::kEarliest);
  EXPECT_CLOSE(sf.violation.seconds, 40.0, 1e-6);
}

// A middle train of a fleet (tests/random_windows/infeasible-fleet-middle-latest-then-earliest.toml
// is the case found): a latest time at x_1 and an earliest time at x_2 that leave the last
// section so little time that x_2 must be passed fast, and the stretch before it so much that
// the train must be slow there. Each window alone is met by the fastest run; together they are
// infeasible by a margin computed here independently (RK4 in x of the full-power and
// full-brake equations, bisection) rather than by the closed forms the solver uses.
struct FullArcs {
  Train tr;
  // d(v)/dx and d(t)/dx on full power (sign +1) or full brake (-1).
  double dv_dx(double v, int sign) const {
    const double r = tr.r0_mps2 + tr.r1_per_s * v + tr.r2_per_m * v * v;
    return sign > 0 ? (tr.power_w_per_kg / v - r) / v : -(tr.brake_mps2 + r) / v;
  }
  // Speed and time after `length_m` from speed v (RK4 in x, v > 0 throughout).
  std::pair<double, double> run(double v, double length_m, int sign, int steps = 20000) const {
    const double h = length_m / steps;
    double t = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double k1 = dv_dx(v, sign), k2 = dv_dx(v + 0.5 * h * k1, sign);
      const double k3 = dv_dx(v + 0.5 * h * k2, sign), k4 = dv_dx(v + h * k3, sign);
      const double v1 = v + h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
      t += h * (1.0 / v + 4.0 / (0.5 * (v + v1)) + 1.0 / v1) / 6.0;  // Simpson in x
      v = v1;
    }
    return {v, t};
  }
  // Least time from speed v over length_m to rest: power to where the brake to rest starts.
  double quickest_to_rest_s(double v, double length_m) const {
    // The brake to rest from u by Simpson's rule in v: dx = v dv / (Q + r), dt = dv / (Q + r).
    auto brake_to_rest = [&](double u) {
      const int m = 2000;
      double x = 0.0, t = 0.0;
      for (int k = 0; k <= m; ++k) {
        const double vk = u * k / m, c = (k == 0 || k == m) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        const double q = tr.brake_mps2 + tr.r0_mps2 + tr.r1_per_s * vk + tr.r2_per_m * vk * vk;
        x += c * vk / q;
        t += c / q;
      }
      return std::make_pair(x * u / (3.0 * m), t * u / (3.0 * m));
    };
    double lo = 0.0, hi = length_m;  // where the brake starts
    for (int k = 0; k < 50; ++k) {
      const double mid = 0.5 * (lo + hi);
      (mid + brake_to_rest(run(v, mid, +1, 2000).first).first < length_m ? lo : hi) = mid;
    }
    const auto [u, t_power] = run(v, lo, +1);
    return t_power + brake_to_rest(u).second;
  }
};

TEST(SingleTrainSolver, LatestThenEarliestTimesThatForceASlowFastRunAreInfeasible) {
  const Train tr{1.1, 0.6, 0.009, 8e-5, 2.5e-5};
  const Track track{{0.0, 30542.0, 32302.0, 35035.0}};
  const FullArcs arcs{tr};
  const double depart = 0.0, arrive = 1749.0, left_s = 132.4;
  const double earliest2 = arrive - left_s;
  // The slowest speed at x_2 from which x_3 is reached in left_s ...
  double v_lo = 5.0, v_hi = 30.0;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (v_lo + v_hi);
    (arcs.quickest_to_rest_s(mid, 2733.0) > left_s ? v_lo : v_hi) = mid;
  }
  const double v2 = 0.5 * (v_lo + v_hi);
  // ... and the slowest run into it: the full-power curve through (x_2, v2), backwards.
  double a_lo = 0.1, a_hi = v2;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (a_lo + a_hi);
    (arcs.run(mid, 1760.0, +1, 4000).first < v2 ? a_lo : a_hi) = mid;
  }
  const double longest_s = arcs.run(0.5 * (a_lo + a_hi), 1760.0, +1).second;
  TimeWindows w = TimeWindows::unconstrained(3, depart, arrive);
  w.earliest_s[2] = earliest2;
  // Just inside the bound the windows are met, by a run the forward integration agrees with.
  // (Within ~1 us of it the solver still ends not_converged: README "Random campaign".)
  for (const double ahead_s : {1e-3, 1.0, 10.0}) {
    w.latest_s[1] = earliest2 - longest_s + ahead_s;
    const Strategy st = SingleTrainSolver().solve(tr, track, w);
    ASSERT_TRUE(st.ok()) << ahead_s << ": " << st.message;
    EXPECT_LE(st.signal_times_s[1], w.latest_s[1] + 1e-9 * arrive);
    EXPECT_GE(st.signal_times_s[2], w.earliest_s[2] - 1e-9 * arrive);
    expect_forward_agrees(tr, track, w, st);
  }
  for (const double short_s : {52.87, 1.0}) {
    w.latest_s[1] = earliest2 - longest_s - short_s;
    const Strategy st = SingleTrainSolver().solve(tr, track, w);
    ASSERT_EQ(st.status, SolveStatus::kInfeasible) << st.message;
    EXPECT_EQ(st.violation.signal, 1);
    EXPECT_EQ(st.violation.bound, BoundKind::kLatest);
    EXPECT_CLOSE(st.violation.seconds, short_s, 0.0, 1e-3) << st.message;
    EXPECT_NE(st.message.find("signal 1"), std::string::npos) << st.message;
  }
}

// Issue 13's second interior region (tests/random_windows/interior-follower-exchange-signal2.toml):
// with the earliest time at x_1 pinned, the pin at x_2 has no solution (the train must pass x_1
// later to meet x_2's window and the arrival); the pin is exchanged. The answer meets every
// window, the forward integration agrees with it, and x_1 is passed after its earliest time.
TEST(SingleTrainSolver, PinWithoutSolutionNextToAnotherIsExchanged) {
  const Track track{{0.0, 7414.3, 14836.6, 22786.4, 25099.4}};
  const Train tr{3.8053820952217023, 0.4200551132091009, 0.008575145473209467, 0.0,
                 3.053735854326164e-05};
  const std::vector<double> s{0.0, 368.383, 834.2714658599211, 1061.5820160328065, 1096.888,
                              1346.007};
  const TimeWindows w = TimeWindows::follower(s);
  const Strategy st = SingleTrainSolver().solve(tr, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  for (int j = 1; j < 4; ++j) EXPECT_GE(st.signal_times_s[j], w.earliest_s[j] - 1e-9 * 1346.0) << j;
  EXPECT_GT(st.signal_times_s[1], w.earliest_s[1] + 1.0);
  expect_forward_agrees(tr, track, w, st);
  // Every window released (pinned or not) costs energy: J is not below the train alone's.
  const Strategy alone =
      SingleTrainSolver().solve(tr, track, TimeWindows::unconstrained(4, w.depart_s, w.arrive_s));
  ASSERT_TRUE(alone.ok());
  EXPECT_GE(st.energy, alone.energy);
}

// J(delta) of a window delta seconds off the train's bound behaves like J0 - c sqrt(delta):
// J0 from two solves off the bound by the general (Newton) path, which the extreme run on
// the bound does not use.
double extrapolated_to_bound(const Train& tr, const Track& tk, TimeWindows w, double* bound_s,
                             double sign) {
  const double base = *bound_s;
  double j[2];
  const double d[2] = {1e-4, 4e-4};
  for (int k = 0; k < 2; ++k) {
    *bound_s = base + sign * d[k];
    const Strategy st = SingleTrainSolver().solve(tr, tk, w);
    EXPECT_TRUE(st.ok()) << "delta " << d[k] << ": " << st.short_report();
    j[k] = st.energy;
  }
  *bound_s = base;
  // sqrt(d1) = 2 sqrt(d0): J0 = J(d0) + (J(d0) - J(d1)).
  return j[0] + (j[0] - j[1]);
}

// A latest time at the fastest run's own time at a signal it passes braking leaves one run:
// the fastest, then a wait at x_n (random campaign, tools/random_windows.cpp: 3 of every 100
// window sets on a bound ended not_converged).
TEST(SingleTrainSolver, LatestTimeOnTheFastestRunGivesTheFastestRun) {
  const Train tr{4.9623194106352742, 0.26122116489290748, 0.0083135645654050221, 0.0,
                 2.6458364388769555e-05};
  const Track tk{{0.0, 2180.2, 10070.5, 13398.9}};
  const FastestRun fr = fastest_run(PhaseIntegrals(tr), tk);
  ASSERT_GT(tk.signals_m[2], fr.switch_position_m);
  TimeWindows w = TimeWindows::unconstrained(3, 0.0, 552.089);
  w.latest_s[2] = fr.signal_times_s[2];
  const Strategy st = SingleTrainSolver().solve(tr, tk, w);
  ASSERT_TRUE(st.ok()) << st.short_report();
  expect_forward_agrees(tr, tk, w, st, 1e-6);
  EXPECT_CLOSE(st.signal_times_s[2], fr.signal_times_s[2], 1e-12);
  EXPECT_CLOSE(st.energy, extrapolated_to_bound(tr, tk, w, &w.latest_s[2], 1.0), 1e-4);
  ASSERT_EQ(st.active, std::vector<int>{2});
  EXPECT_EQ(st.d_energy_d_latest[2], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(st.d_energy_d_arrive, 0.0);  // the wait at x_n absorbs it
  EXPECT_FALSE(std::signbit(st.d_energy_d_arrive));  // printed as 0, not -0
  EXPECT_EQ(st.phases.back().kind, PhaseKind::kWait);
}

// A latest time 27 us above the fastest run's time at its signal (random campaign, seed 2,
// scenario 4, set 1; tests/random_windows/within-1ms-leader-peak-exit-line.toml): the block
// before it powers almost to the signal and coasts a few metres. Its time is stationary in
// the coast's length there (the fastest run's time is the least), the price of time grows as
// 1 / the coast's length, and kPeak's cut depth with it (past -1e4, where Newton stalled): the
// block is solved as kPeakExitLine, the line fixed by its value at the exit speed. Checked
// independently: the windows, the forward integration of the controls, Pontryagin's
// conditions on the returned line (a peak: through (w, phi(w)), steeper than phi there, zero
// at the pin where the zero-price block after it starts), and the pin's sensitivity by
// central differences.
TEST(SingleTrainSolver, LatestTimeJustAboveTheFastestRunsIsSolvedPastTheFold) {
  const Train tr{4.6564976458466107, 0.33763620994993759, 0.005937853241269238,
                 2.5720370139503846e-05, 0.0};
  const Track tk{{0.0, 16233.700000000001, 62907.5, 95823.699999999997}};
  const TimeWindows w = TimeWindows::leader({0.0, 652.673, 1010.986353594645, 1561.7619999999999});
  const FastestRun fr = fastest_run(PhaseIntegrals(tr), tk);
  const double delta_s = w.latest_s[2] - fr.signal_times_s[2];
  ASSERT_GT(delta_s, 0.0);
  ASSERT_LT(delta_s, 1e-4);
  const Strategy st = SingleTrainSolver().solve(tr, tk, w);
  ASSERT_TRUE(st.ok()) << st.short_report();
  ASSERT_EQ(st.active, std::vector<int>{2});
  ASSERT_EQ(st.blocks.size(), 2u);
  EXPECT_STREQ(st.blocks[0].shape, "peak_exit_line");
  EXPECT_EQ(st.signal_times_s[2], w.latest_s[2]);
  EXPECT_LE(st.signal_times_s[1], w.latest_s[1]);
  expect_forward_agrees(tr, tk, w, st);
  // Pontryagin on block 0: power to the switch speed w, then coast to the pin at v2 < w;
  // the line lambda v - mu passes through (w, phi(w)) and is steeper than phi there (the
  // switching function changes sign at w), and meets the zero line of the block after it at
  // v2 (continuity of the costate into that block's brake).
  const Block& b0 = st.blocks[0];
  const double ws = b0.hold_speed_mps, v2 = st.signal_speeds_mps[2];
  ASSERT_GT(ws, v2);
  EXPECT_CLOSE(b0.lambda * ws - b0.mu, tr.phi(ws), 1e-9);
  EXPECT_GT(b0.lambda, tr.phi_slope(ws));
  EXPECT_NEAR(b0.lambda * v2 - b0.mu, 0.0, 1e-9 * b0.mu);
  EXPECT_EQ(st.blocks[1].lambda, 0.0);
  EXPECT_EQ(st.blocks[1].mu, 0.0);
  // The price of time is far above that of the train alone (it grows as 1 / sqrt(delta)).
  EXPECT_LT(st.d_energy_d_latest[2], -100.0);
  // J(s) ~ J0 - c sqrt(s - s_fastest) here: a central difference with step h errs by
  // |J'| (h / delta)^2 / 8 (2e-3 at h = delta / 8), and the rounding of each energy (below)
  // adds 4 J/kg/s (1.5e-4 of |J'|) over 2 h = 7 us.
  const double h = delta_s / 8.0;
  EXPECT_CLOSE(st.d_energy_d_latest[2],
               central_energy_slope(tr, tk, w, [](TimeWindows& v) -> double& { return v.latest_s[2]; }, h), 3e-3);
  // The departure moves the fastest run's time with it (the same fold); the arrival only the
  // zero-price tail's, which costs nothing.
  EXPECT_CLOSE(st.d_energy_d_depart, central_energy_slope(tr, tk, w, depart_of, h), 3e-3);
  // Each energy carries |dJ/ds_2| (2.7e4 J/kg/s) times the rounding of the pin's block time
  // (the residual tolerance 1e-12 of its 1e3 s): 3e-5 J/kg, 1.5e-5 J/kg/s over 2 s.
  EXPECT_NEAR(st.d_energy_d_arrive, central_energy_slope(tr, tk, w, arrive_of, 1.0), 1.5e-5);
}

// A latest time 0.7 ms above the fastest run's time at a signal the fastest run passes on its
// final brake (random campaign, seed 5, scenario 0, set 6;
// tests/random_windows/within-1ms-leader-on-the-brake.toml). The single journey passes x_4 on
// its final brake too, so its split at the natural time has no second half that goes on
// braking; with brake exits the first half brakes into x_4 and the second brakes on to rest
// (kWaitEnd below zero), and the continuation starts from there. The answer: power, coast 12 m,
// brake into x_4, brake to rest, wait at x_n. Checked independently: the forward integration,
// Pontryagin's conditions on the returned lines, and the sensitivities by central differences.
TEST(SingleTrainSolver, LatestTimeJustAboveTheFastestRunsOnItsBrakeIsSolved) {
  const Train tr{3.2844201765234402, 0.38961707301554649, 0.0011395257542037417, 0.0,
                 9.1229937938062707e-06};
  const Track tk{{0.0, 418.60000000000002, 556.60000000000002, 993.20000000000005, 1534.7, 1793.2}};
  const TimeWindows w = TimeWindows::leader({0.0, 42.396999999999998, 47.440292627247423,
                                             69.863596403054245, 98.024498178836353,
                                             139.04300000000001});
  const FastestRun fr = fastest_run(PhaseIntegrals(tr), tk);
  ASSERT_LT(fr.switch_position_m, tk.signals_m[4]);  // x_4 lies on the fastest run's brake
  const double delta_s = w.latest_s[4] - fr.signal_times_s[4];
  ASSERT_GT(delta_s, 0.0);
  ASSERT_LT(delta_s, 1e-3);
  const Strategy st = SingleTrainSolver().solve(tr, tk, w);
  ASSERT_TRUE(st.ok()) << st.short_report();
  ASSERT_EQ(st.active, std::vector<int>{4});
  ASSERT_EQ(st.blocks.size(), 2u);
  EXPECT_EQ(st.signal_times_s[4], w.latest_s[4]);
  for (int j = 1; j < 4; ++j) EXPECT_LE(st.signal_times_s[j], w.latest_s[j]) << j;
  expect_forward_agrees(tr, tk, w, st);
  // Pontryagin: block 0 powers to w, coasts to where its line lambda v - mu is zero and brakes
  // below it (the line passes through (w, phi(w)), steeper than phi there); through x_4 the
  // train brakes on, on the line lambda_1 v of the block after it, equal to block 0's there
  // (continuity of the costate L / (Q + r) of a brake); then it waits at x_n.
  ASSERT_EQ(st.phases.size(), 5u);
  const PhaseKind kinds[5] = {PhaseKind::kPower, PhaseKind::kCoast, PhaseKind::kBrake,
                              PhaseKind::kBrake, PhaseKind::kWait};
  for (int p = 0; p < 5; ++p) EXPECT_EQ(st.phases[p].kind, kinds[p]) << p;
  const Block& b0 = st.blocks[0];
  const Block& b1 = st.blocks[1];
  const double ws = st.phases[0].v_end_mps, vb = st.phases[1].v_end_mps, v4 = st.signal_speeds_mps[4];
  EXPECT_CLOSE(b0.lambda * ws - b0.mu, tr.phi(ws), 1e-9);
  EXPECT_GT(b0.lambda, tr.phi_slope(ws));
  EXPECT_NEAR(b0.lambda * vb - b0.mu, 0.0, 1e-9 * b0.mu);
  EXPECT_CLOSE(b1.lambda * v4 - b1.mu, b0.lambda * v4 - b0.mu, 1e-9, 1e-9 * b0.mu);
  EXPECT_LT(b1.lambda, 0.0);
  EXPECT_EQ(b1.mu, 0.0);
  EXPECT_GT(st.phases[4].t_end_s - st.phases[4].t_start_s, 1.0);
  EXPECT_LT(st.d_energy_d_latest[4], -100.0);
  // J ~ J0 - c sqrt(s - s_fastest) here too: central differences with h = delta / 8 err by
  // ~2e-3 of |J'| (see the test above); each energy carries |dJ/ds_4| (9e2 J/kg/s) times the
  // time rounding of its block (1e-12 of 1e2 s), 1e-7 J/kg, 1e-3 J/kg/s over 2 h.
  const double h = delta_s / 8.0;
  EXPECT_CLOSE(st.d_energy_d_latest[4],
               central_energy_slope(tr, tk, w, [](TimeWindows& v) -> double& { return v.latest_s[4]; }, h), 3e-3);
  EXPECT_CLOSE(st.d_energy_d_depart, central_energy_slope(tr, tk, w, depart_of, h), 3e-3);
  // The wait at x_n absorbs a later arrival: no cost.
  EXPECT_EQ(st.d_energy_d_arrive, 0.0);
  EXPECT_NEAR(central_energy_slope(tr, tk, w, arrive_of, 1.0), 0.0, 1e-6);
}

// Seed 11, scenario 211, window set 2 of the random campaign (tests/random_windows/
// within-1s-leader-late-final-run.toml): the latest time at x_2 leaves 0.93 s over the fastest
// run's; after it the train needs no traction, and the coast passes x_4 before its latest time.
// With brake exits the loop pins 4L first (the single journey misses it), cannot add 2L to it,
// and its fallbacks spend the work budget; the exchange reaches {2L} with a zero-price final
// block that brakes first and passes x_4 late, and the run that passes it earliest (coast,
// brake to rest, wait: wait_late_at_end) was refused by the spent budget. It is not any more.
TEST(SingleTrainSolver, LatePinThenTheEarliestPassingRunAfterASpentBudget) {
  const Train tr{4.7695639652575892, 0.758367199801942, 0.0036370362446204894, 0.0,
                 5.4976409444597195e-06};
  const Track tk{{0.0, 208.90000000000001, 599.20000000000005, 1275.9000000000001,
                  2045.8000000000002, 2174.0}};
  const TimeWindows w = TimeWindows::leader({0.0, 39.426000000000002, 44.98683130500298,
                                             130.48283671107606, 138.65959566178807,
                                             178.66200000000001});
  const Strategy st = SingleTrainSolver().solve(tr, tk, w);
  ASSERT_TRUE(st.ok()) << st.short_report();
  ASSERT_EQ(st.active, std::vector<int>{2});
  ASSERT_EQ(st.blocks.size(), 2u);
  EXPECT_EQ(st.signal_times_s[2], w.latest_s[2]);
  for (int j = 1; j < 5; ++j) EXPECT_LE(st.signal_times_s[j], w.latest_s[j]) << j;
  EXPECT_LT(st.signal_times_s[4], w.latest_s[4] - 1.0);  // the coast passes x_4 in time
  expect_forward_agrees(tr, tk, w, st);
  // Pontryagin: block 0 powers to w and coasts into x_2 on the line through (w, phi(w)),
  // steeper than phi there, whose value at x_2 is zero (continuity of the costate L / r of a
  // coast into the zero-price block after it); that block coasts, brakes to rest and waits.
  ASSERT_EQ(st.phases.size(), 5u);
  const PhaseKind kinds[5] = {PhaseKind::kPower, PhaseKind::kCoast, PhaseKind::kCoast,
                              PhaseKind::kBrake, PhaseKind::kWait};
  for (int p = 0; p < 5; ++p) EXPECT_EQ(st.phases[p].kind, kinds[p]) << p;
  const Block& b0 = st.blocks[0];
  const double ws = st.phases[0].v_end_mps, v2 = st.signal_speeds_mps[2];
  EXPECT_CLOSE(b0.lambda * ws - b0.mu, tr.phi(ws), 1e-9);
  EXPECT_GT(b0.lambda, tr.phi_slope(ws));
  EXPECT_NEAR(b0.lambda * v2 - b0.mu, 0.0, 1e-9 * b0.mu);
  EXPECT_EQ(st.blocks[1].lambda, 0.0);
  EXPECT_EQ(st.blocks[1].mu, 0.0);
  EXPECT_GT(st.phases[4].t_end_s - st.phases[4].t_start_s, 1.0);
  EXPECT_LT(st.d_energy_d_latest[2], 0.0);
  // Central differences of the energy in the pinned time, the departure and the arrival.
  EXPECT_CLOSE(st.d_energy_d_latest[2],
               central_energy_slope(tr, tk, w, [](TimeWindows& v) -> double& { return v.latest_s[2]; }, 1e-3), 1e-4);
  EXPECT_CLOSE(st.d_energy_d_depart, central_energy_slope(tr, tk, w, depart_of, 1e-3), 1e-4);
  EXPECT_EQ(st.d_energy_d_arrive, 0.0);
  EXPECT_NEAR(central_energy_slope(tr, tk, w, arrive_of, 1.0), 0.0, 1e-6);
}

// The mirror image: an earliest time at the latest possible time at a signal passed under
// full power leaves the latest run, a wait at x_0 and then the fastest run.
TEST(SingleTrainSolver, EarliestTimeAtTheLatestPossibleTimeGivesTheLatestRun) {
  const Train tr = seed_train();
  const FastestRun fr = fastest_run(PhaseIntegrals(tr), kSeedTrack);
  ASSERT_LT(kSeedTrack.signals_m[3], fr.switch_position_m);
  TimeWindows w = TimeWindows::unconstrained(4, 1200.0, 8400.0);
  w.earliest_s[3] = 8400.0 - (fr.journey_time_s() - fr.signal_times_s[3]);
  const Strategy st = SingleTrainSolver().solve(tr, kSeedTrack, w);
  ASSERT_TRUE(st.ok()) << st.short_report();
  expect_forward_agrees(tr, kSeedTrack, w, st, 1e-6);
  EXPECT_CLOSE(st.energy, extrapolated_to_bound(tr, kSeedTrack, w, &w.earliest_s[3], -1.0), 1e-4);
  EXPECT_EQ(st.d_energy_d_earliest[3], std::numeric_limits<double>::infinity());
  EXPECT_EQ(st.d_energy_d_depart, 0.0);  // the wait at x_0 absorbs it
  EXPECT_EQ(st.phases.front().kind, PhaseKind::kWait);
  // The one run there is misses a latest time elsewhere: infeasible, with the seconds.
  w.latest_s[1] = 1200.0 + (8400.0 - 1200.0 - fr.journey_time_s()) + fr.signal_times_s[1] - 5.0;
  const Strategy bad = SingleTrainSolver().solve(tr, kSeedTrack, w);
  EXPECT_EQ(bad.status, SolveStatus::kInfeasible);
  EXPECT_EQ(bad.violation.signal, 1);
  EXPECT_CLOSE(bad.violation.seconds, 5.0, 1e-6);
}

TEST(SingleTrainSolver, BadParametersAreInvalidInputNamingTheField) {
  const SingleTrainSolver solver;
  Train bad = seed_train();
  bad.power_w_per_kg = -1.0;
  Strategy st = solver.solve(bad, kSeedTrack, TimeWindows::unconstrained(4, 0, 7200));
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("power"), std::string::npos) << st.message;

  bad = seed_train();
  bad.r2_per_m = std::nan("");
  st = solver.solve(bad, kSeedTrack, TimeWindows::unconstrained(4, 0, 7200));
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("resistance[2]"), std::string::npos) << st.message;

  const Track backwards{{0.0, 20000.0, 20000.0, 144000.0}};
  st = solver.solve(seed_train(), backwards, TimeWindows::unconstrained(3, 0, 7200));
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("signals[2]"), std::string::npos) << st.message;

  TimeWindows w = TimeWindows::unconstrained(4, 0, 7200);
  w.latest_s[1] = std::nan("");
  st = solver.solve(seed_train(), kSeedTrack, w);
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("latest_s[1]"), std::string::npos) << st.message;

  st = solver.solve(seed_train(), kSeedTrack, TimeWindows::unconstrained(4, 100, 50));
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
}

// What the exact solver cannot solve yet is refused by name, never solved as level track.
TEST(SingleTrainSolver, RealLineInputItCannotSolveIsRefusedByName) {
  const SingleTrainSolver solver;
  const TimeWindows w = TimeWindows::unconstrained(4, 0, 7200);
  Track graded = kSeedTrack;  // a steep downhill next to a steep uphill: not yet solved
  graded.gradients = {{0.0, 0.0}, {30000.0, -8.0}, {31000.0, 25.0}, {32000.0, 0.0}};
  Strategy st = solver.solve(seed_train(), graded, w);
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("track.gradient"), std::string::npos) << st.message;
  Track flat_rows = kSeedTrack;
  flat_rows.gradients = {{0.0, 0.0}};
  flat_rows.speed_limits = {{0.0, std::numeric_limits<double>::infinity()}};
  EXPECT_EQ(solver.solve(seed_train(), flat_rows, w).status, SolveStatus::kOptimal);
  Train limited = seed_train();
  // Just below the run's hold speed: feasible, binding, and held at the maximum speed (the
  // graded path, tests/test_graded_track.cpp HoldAtTheLinesHighestSpeedLimit).
  limited.max_speed_mps = solver.solve(seed_train(), kSeedTrack, w).hold_speeds_mps[0] - 0.1;
  st = solver.solve(limited, kSeedTrack, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_GT(st.energy, solver.solve(seed_train(), kSeedTrack, w).energy);
  for (const Phase& ph : st.phases) {
    if (ph.kind == PhaseKind::kHold) {
      EXPECT_EQ(ph.v_start_mps, limited.max_speed_mps);
    }
  }
  limited.max_speed_mps = 30.0;  // above it: inactive, the level optimum (another engine)
  st = solver.solve(limited, kSeedTrack, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_CLOSE(st.energy, solver.solve(seed_train(), kSeedTrack, w).energy, 1e-10);
  limited.max_speed_mps = 200.0;  // above the top speed: no constraint
  EXPECT_EQ(solver.solve(limited, kSeedTrack, w).status, SolveStatus::kOptimal);
}

// The Newton Jacobian is assembled from the derivatives the block shapes carry (the phase
// integrals' integrands at the arc ends, chained through each shape's line): checked
// against central differences of the residual on random chains of three blocks in every
// shape each position allows, both exit rules. A central difference with step h errs by
// ~h^2 |f'''| / 6 (truncation) plus ~eps |f| / h (rounding); with h = 1e-5 (relative to the
// unknown) and residuals and unknowns of order one both stay below 1e-9, so a tolerance of
// 1e-6 (relative to max(1, |J|)) passes an exact Jacobian and fails a wrong term by far. An
// entry whose forward and backward quotients differ by more than 1e-3 (relative; a smooth
// residual gives h |f''| ~ 1e-5) straddles a branch of the trajectory (a shape's own kink,
// where the derivative is one-sided) and is skipped; at most one entry in twenty may be.
TEST(SingleTrainSolver, AnalyticJacobianMatchesCentralDifferences) {
  using namespace detail;
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const SolverTolerances tol;
  int checked = 0, skipped = 0;
  int per_shape[kShapeCount] = {};
  for (int trial = 0; trial < 3000; ++trial) {
    const Train tr = random_train(rng);
    const PhaseIntegrals integrals(tr);
    const double v_top = integrals.top_speed_mps();
    const LineScale scale(tr, v_top);
    const std::vector<BlockSpec> specs = testing::random_specs(rng, v_top);
    const std::vector<BlockShape> shapes = testing::random_shapes(rng);
    std::vector<double> z(Unknowns::size_for(3));
    auto xi_of = [&](double lo, double hi) {
      return coord_of(v_top * (lo + (hi - lo) * u(rng)), v_top);
    };
    for (int b = 0; b < 3; ++b) {
      double& w = z[Unknowns::index(b, Unknowns::kW)];
      double& sg = z[Unknowns::index(b, Unknowns::kSigma)];
      switch (shapes[b]) {
        case BlockShape::kTangent: w = xi_of(0.3, 0.95); sg = 0.5 * u(rng); break;
        case BlockShape::kPeak:
        case BlockShape::kValley: w = xi_of(0.3, 0.95); sg = -0.01 - 0.5 * u(rng); break;
        case BlockShape::kPure: w = 0.5 + u(rng); sg = 0.5 + u(rng); break;
        case BlockShape::kIdle:
        case BlockShape::kIdleLate:
        case BlockShape::kWaitEndLate: w = 0.3 + 0.65 * u(rng); sg = 0.3 + 0.65 * u(rng); break;
        case BlockShape::kWaitStart: w = tr.r0_mps2 / scale.lambda_ref * u(rng); sg = 0.5 * u(rng); break;
        case BlockShape::kWaitEnd: w = -0.5 + 2.5 * u(rng); sg = 0.5 * u(rng); break;
        case BlockShape::kFastest:
        case BlockShape::kFastestTail: w = u(rng); sg = 0.01 * u(rng); break;
        case BlockShape::kPeakExitLine: w = xi_of(0.3, 0.95); sg = u(rng) - 0.5; break;
        case BlockShape::kCount: break;
      }
      // A quarter of the end speeds lie within e^-5 to e^-20 of the top speed, where the
      // continuity row is measured against the amplified rounding of a power arc's costate.
      if (b < 2)
        z[Unknowns::index(b, Unknowns::kU)] = u(rng) < 0.25 ? 5.0 + 15.0 * u(rng) : xi_of(0.2, 0.95);
    }
    const BlockModel model(integrals, tol, specs, trial % 2 == 1);
    std::vector<double> f, fp, fm, fp2, fm2;
    std::vector<BlockTrajectory> trajectories;
    JacobianEntries entries;
    if (!model.residual(Unknowns(z), shapes, f, trajectories, &entries)) continue;
    const int n = model.n_unknowns();
    std::vector<double> jac(n * n, 0.0);
    for (const auto& e : entries) jac[e.row() * n + e.col()] += e.value();
    for (int c = 0; c < n; ++c) {
      const double h = 1e-5 * std::max(1.0, std::abs(z[c]));
      auto at = [&](double dz, std::vector<double>& out) {
        std::vector<double> zz = z;
        zz[c] += dz;
        return model.residual(Unknowns(zz), shapes, out);
      };
      if (!at(h, fp) || !at(-h, fm) || !at(0.5 * h, fp2) || !at(-0.5 * h, fm2)) {
        skipped += n;
        continue;
      }
      for (int r = 0; r < n; ++r) {
        const double forward = (fp[r] - f[r]) / h, backward = (f[r] - fm[r]) / h;
        const double d2 = (fp2[r] - fm2[r]) / h;  // central, step h/2
        if (std::abs(forward - backward) > 1e-3 * std::max(1.0, std::abs(d2))) {
          ++skipped;
          continue;
        }
        ++checked;
        ++per_shape[static_cast<int>(shapes[r / Unknowns::kPerBlock])];
        EXPECT_CLOSE(jac[r * n + c], d2, 1e-6, 1e-6)
            << "row " << r << " col " << c << " shapes " << to_string(shapes[0]) << " "
            << to_string(shapes[1]) << " " << to_string(shapes[2]) << " brake exits "
            << (trial % 2);
      }
    }
  }
  EXPECT_GE(checked, 19 * skipped);
  for (int s = 0; s < kShapeCount; ++s)
    EXPECT_GE(per_shape[s], 200) << to_string(static_cast<BlockShape>(s));
  std::printf("[ jacobian ] %d entries checked, %d skipped\n", checked, skipped);
}

// kPeakExitLine is kPeak with another unknown for the same line (its value at the exit speed
// instead of the cut depth): on random peaks of a middle block, the block drawn in the new
// shape from the line's value at its exit is the same trajectory (distance, time, energy,
// line), so the continuation's switch into it (PinOperations::switch_shape) is continuous.
TEST(SingleTrainSolver, PeakExitLineIsThePeaksTrajectory) {
  using namespace detail;
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const SolverTolerances tol;
  int compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Train tr = random_train(rng);
    const PhaseIntegrals integrals(tr);
    const double v_top = integrals.top_speed_mps();
    const LineScale scale(tr, v_top);
    const std::vector<BlockSpec> specs = testing::random_specs(rng, v_top);
    const BlockModel model(integrals, tol, specs, trial % 2 == 1);
    std::vector<double> z(Unknowns::size_for(3));
    const double w = v_top * (0.3 + 0.65 * u(rng));
    z[Unknowns::index(1, Unknowns::kW)] = coord_of(w, v_top);
    // Cut depths down to -1e4 (the fold's range), exit speeds below w.
    z[Unknowns::index(1, Unknowns::kSigma)] = -std::pow(10.0, -3.0 + 7.0 * u(rng));
    z[Unknowns::index(0, Unknowns::kU)] = coord_of(v_top * (0.1 + 0.85 * u(rng)), v_top);
    z[Unknowns::index(1, Unknowns::kU)] = coord_of(w * (1.0 - std::pow(10.0, -6.0 + 5.0 * u(rng))), v_top);
    const BlockTrajectory peak = model.trajectory(1, Unknowns(z), BlockShape::kPeak);
    if (!peak.finite) continue;
    const double u_out = model.u_out(Unknowns(z), 1);
    std::vector<double> z2 = z;
    z2[Unknowns::index(1, Unknowns::kSigma)] =
        (peak.lambda.value() * u_out - peak.mu.value()) / scale.mu_ref;
    const BlockTrajectory alt = model.trajectory(1, Unknowns(z2), BlockShape::kPeakExitLine);
    ASSERT_TRUE(alt.finite);
    EXPECT_CLOSE(alt.distance_m.value(), peak.distance_m.value(), 1e-12);
    EXPECT_CLOSE(alt.time_s.value(), peak.time_s.value(), 1e-12);
    EXPECT_CLOSE(alt.energy, peak.energy, 1e-12);
    // The line from two of its points, one of them (u_out) within 1e-6 of w: its slope carries
    // the rounding of w - u_out (eps w / (w - u_out), up to 2e-10).
    EXPECT_CLOSE(alt.lambda.value(), peak.lambda.value(), 1e-9);
    EXPECT_CLOSE(alt.lambda.value() * w - alt.mu.value(), tr.phi(w), 1e-9);
    ++compared;
  }
  EXPECT_GE(compared, 1000);
}

// The Newton step of a long chain is solved by banded LU (inner/banded_lu.hpp): on random
// matrices of the Jacobian's band (three sub- and three super-diagonals, zero diagonals
// among them so that rows must be exchanged, repeated entries summed) it gives the dense
// fully pivoted LU's solution, and it reports a singular matrix as such.
TEST(SingleTrainSolver, BandedLUSolvesAsDenseLU) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 20 + 17 * trial;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = std::max(0, i - 3); j <= std::min(n - 1, i + 3); ++j) {
        if (i == j && (i + trial) % 3 == 0) continue;  // a zero pivot unless rows exchange
        const double a = u(rng);
        entries.emplace_back(i, j, 0.25 * a);
        entries.emplace_back(i, j, 0.75 * a);
        dense(i, j) = a;
      }
    }
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&]() { return u(rng); });
    detail::BandedLU lu;
    ASSERT_TRUE(lu.factorize(n, entries)) << n;
    Eigen::VectorXd x = b;
    lu.solve(x);
    const Eigen::VectorXd x_dense = dense.fullPivLu().solve(b);
    const double cond = dense.norm() * dense.inverse().norm();
    EXPECT_LT((x - x_dense).norm(), 1e-13 * cond * x_dense.norm()) << n;
    EXPECT_LT((dense * x - b).norm(), 1e-12 * cond * b.norm()) << n;
  }
  // Two equal rows: singular.
  std::vector<Eigen::Triplet<double>> singular{{0, 0, 1.0}, {0, 1, 2.0}, {1, 0, 1.0}, {1, 1, 2.0}};
  detail::BandedLU lu;
  EXPECT_FALSE(lu.factorize(2, singular));
}


// Bit for bit: the same doubles (NaN where NaN), not within a tolerance.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
void expect_same_strategy(const Strategy& a, const Strategy& b, int step) {
  ASSERT_EQ(a.status, b.status) << step;
  EXPECT_EQ(a.message, b.message) << step;
  EXPECT_TRUE(same_bits(a.energy, b.energy)) << step << ": " << a.energy << " vs " << b.energy;
  auto same = [&](const std::vector<double>& x, const std::vector<double>& y, const char* what) {
    ASSERT_EQ(x.size(), y.size()) << what << " " << step;
    for (size_t i = 0; i < x.size(); ++i) EXPECT_TRUE(same_bits(x[i], y[i])) << what << " " << step << " " << i;
  };
  same(a.hold_speeds_mps, b.hold_speeds_mps, "hold_speeds_mps");
  same(a.signal_speeds_mps, b.signal_speeds_mps, "signal_speeds_mps");
  same(a.signal_times_s, b.signal_times_s, "signal_times_s");
  same(a.d_energy_d_earliest, b.d_energy_d_earliest, "d_energy_d_earliest");
  same(a.d_energy_d_latest, b.d_energy_d_latest, "d_energy_d_latest");
  EXPECT_TRUE(same_bits(a.brake_speed_mps, b.brake_speed_mps)) << step;
  EXPECT_TRUE(same_bits(a.d_energy_d_depart, b.d_energy_d_depart)) << step;
  EXPECT_TRUE(same_bits(a.d_energy_d_arrive, b.d_energy_d_arrive)) << step;
  EXPECT_EQ(a.active, b.active) << step;
  EXPECT_EQ(a.active_bound, b.active_bound) << step;
  ASSERT_EQ(a.blocks.size(), b.blocks.size()) << step;
  for (size_t i = 0; i < a.blocks.size(); ++i) {
    const Block &x = a.blocks[i], &y = b.blocks[i];
    EXPECT_EQ(x.first_section, y.first_section) << step;
    EXPECT_EQ(x.last_section, y.last_section) << step;
    EXPECT_STREQ(x.shape, y.shape) << step;
    EXPECT_EQ(x.has_hold, y.has_hold) << step;
    for (auto [p, q] : {std::pair{x.lambda, y.lambda}, {x.mu, y.mu}, {x.hold_speed_mps, y.hold_speed_mps},
                        {x.hold_length_m, y.hold_length_m}})
      EXPECT_TRUE(same_bits(p, q)) << step << " block " << i;
  }
  ASSERT_EQ(a.phases.size(), b.phases.size()) << step;
  for (size_t i = 0; i < a.phases.size(); ++i) {
    const Phase &x = a.phases[i], &y = b.phases[i];
    EXPECT_EQ(x.kind, y.kind) << step;
    for (auto [p, q] : {std::pair{x.x_start_m, y.x_start_m}, {x.x_end_m, y.x_end_m},
                        {x.v_start_mps, y.v_start_mps}, {x.v_end_mps, y.v_end_mps},
                        {x.t_start_s, y.t_start_s}, {x.t_end_s, y.t_end_s}, {x.energy, y.energy}})
      EXPECT_TRUE(same_bits(p, q)) << step << " phase " << i;
  }
  EXPECT_EQ(a.violation.signal, b.violation.signal) << step;
  EXPECT_EQ(a.violation.bound, b.violation.bound) << step;
  EXPECT_TRUE(same_bits(a.violation.seconds, b.violation.seconds)) << step;
  EXPECT_EQ(a.newton_iterations, b.newton_iterations) << step;
  EXPECT_EQ(a.active_set_iterations, b.active_set_iterations) << step;
  EXPECT_EQ(a.warm_start.empty(), b.warm_start.empty()) << step;
}

// Re-solving a strategy in place (resolve, which reuses its storage) gives what solve()
// from its warm start gives, bit for bit, along a chain of solves as an outer search makes
// them: small moves, moves that change the active set, an infeasible timetable (whose
// result has no warm start: the next one is cold), another train, and a default strategy
// (cold). Each answer is also checked against the forward integration of its controls.
TEST(SingleTrainSolver, ResolveInPlaceGivesSolvesAnswerBitForBit) {
  const Train tr = seed_train();
  Train stronger = tr;
  stronger.power_w_per_kg *= 1.1;
  const SingleTrainSolver solver;
  const std::vector<double> base(kSeedTimes.begin(), kSeedTimes.begin() + 5);
  Strategy by_value = solver.solve(tr, kSeedTrack, TimeWindows::leader(base));
  Strategy in_place = solver.solve(tr, kSeedTrack, TimeWindows::leader(base));
  ASSERT_TRUE(in_place.ok());
  Strategy fresh;  // a default strategy: resolve solves cold
  int step = 0, changed_active = 0, infeasible = 0;
  for (double shift : {0.5, -3.0, 7.0, -300.0, -30.0, 20.0, -5000.0, 400.0, 900.0, 2.0, -1.0}) {
    for (int k = 0; k < 3; ++k, ++step) {
      std::vector<double> s = base;
      s[2] += shift + 0.7 * k;
      s[1] += 0.3 * shift - 0.2 * k;
      const Train& train = step % 7 == 6 ? stronger : tr;
      const TimeWindows w = step % 2 == 0 ? TimeWindows::leader(s)
                                          : TimeWindows::follower({0.0, s[1], s[2], s[3], s[4], s[4] + 1200.0});
      const std::vector<int> before = in_place.active;
      by_value = solver.solve(train, kSeedTrack, w, by_value.warm_start);
      solver.resolve(train, kSeedTrack, w, in_place);
      expect_same_strategy(in_place, by_value, step);
      if (in_place.ok()) {
        expect_forward_agrees(train, kSeedTrack, w, in_place);
        changed_active += in_place.active != before ? 1 : 0;
      } else {
        infeasible += in_place.status == SolveStatus::kInfeasible ? 1 : 0;
      }
      solver.resolve(train, kSeedTrack, w, fresh);
      expect_same_strategy(fresh, solver.solve(train, kSeedTrack, w), step);
      fresh = Strategy{};
    }
  }
  EXPECT_GT(changed_active, 0);
  EXPECT_GT(infeasible, 0);
}

}  // namespace
}  // namespace ttsep
