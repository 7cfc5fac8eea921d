// Fleets of k trains (outer/fleet.hpp, outer/timetable.hpp, the fleet side of
// outer/separation_problem.hpp, [[train]] scenarios): the timetable seam, k = 2 against the
// two-train problem, fleet optima and their certificates, the gradient against finite
// differences, partial re-solves, bounds and the reports of impossible fleets.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/commands.hpp"
#include "app/optimize_command.hpp"
#include "app/scenario.hpp"
#include "expect_close.hpp"
#include "inner/single_train_solver.hpp"
#include "outer/local_search.hpp"
#include "outer/outer_search.hpp"
#include "outer/separation_problem.hpp"
#include "outer/thread_pool.hpp"
#include "outer/timetable.hpp"

namespace {

using namespace ttsep;
using namespace ttsep::outer;

struct TrainSpec {
  std::string name;
  double power, brake, r0, r1, r2;
  double depart;  // < 0: omitted
  double journey;
};

std::string fleet_toml(const std::vector<double>& signals, const std::vector<TrainSpec>& trains,
                       const std::string& extra = "") {
  std::ostringstream t;
  t.precision(17);
  t << "name = \"fleet\"\n[track]\nsignals = [";
  for (std::size_t i = 0; i < signals.size(); ++i) t << (i ? ", " : "") << signals[i];
  t << "]\n";
  for (const TrainSpec& s : trains) {
    t << "[[train]]\nname = \"" << s.name << "\"\npower = " << s.power << "\nbrake = " << s.brake
      << "\nresistance = [" << s.r0 << ", " << s.r1 << ", " << s.r2 << "]\n";
    if (s.depart >= 0.0) t << "depart = " << s.depart << "\n";
    t << "journey_time = " << s.journey << "\n";
  }
  return t.str() + extra;
}

const std::vector<double> kSeedSignals = {0.0, 20000.0, 84000.0, 132000.0, 144000.0};
const std::vector<double> kLine8 = {0, 2500, 5200, 7400, 10100, 12600, 15000, 17800, 20000};

TrainSpec seed_train(const std::string& name, double depart) {
  return {name, 3.0, 0.3, 6.75e-3, 0.0, 5e-5, depart, 7200.0};
}

// Four different trains on the 8-section line, departing every `headway` seconds.
std::vector<TrainSpec> mixed(int k, double headway, double journey) {
  const TrainSpec all[] = {{"A", 1.0, 0.5, 0.006, 1e-4, 2e-5, -1.0, journey},
                           {"B", 1.2, 0.55, 0.011, 7e-5, 2.8e-5, 0.0, journey},
                           {"C", 0.9, 0.5, 0.007, 1e-4, 2e-5, 0.0, journey},
                           {"D", 1.1, 0.6, 0.009, 8e-5, 2.5e-5, 0.0, journey}};
  std::vector<TrainSpec> v(all, all + k);
  for (int i = 1; i < k; ++i) v[static_cast<std::size_t>(i)].depart = i * headway;
  return v;
}

FleetLine fleet_of(const std::string& toml) { return app::fleet_of(app::parse_scenario(toml, "test")); }

std::string scenario_error(const std::string& toml) {
  try {
    app::parse_scenario(toml, "test");
  } catch (const app::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

// The separation rule on the solved runs themselves (docs/theory.md §6): train p has passed x_j
// before train p+1 passes x_{j-1}. Independent of the appointed times.
void expect_separated(const SeparationProblem& p, const SeparationEvaluation& e) {
  const int n = p.n_sections();
  for (int q = 0; q + 1 < p.n_trains(); ++q) {
    const std::vector<double>& a = e.trains[static_cast<std::size_t>(q)].signal_times_s;
    const std::vector<double>& b = e.trains[static_cast<std::size_t>(q) + 1].signal_times_s;
    ASSERT_EQ(a.size(), static_cast<std::size_t>(n) + 1);
    ASSERT_EQ(b.size(), static_cast<std::size_t>(n) + 1);
    for (int j = 1; j <= n; ++j) {
      EXPECT_LE(a[static_cast<std::size_t>(j)], b[static_cast<std::size_t>(j) - 1] + 1e-6)
          << "pair " << q << " at x_" << j;
    }
  }
}

// --- the timetable seam ---

TEST(Timetable, TwoTrainWindowsAreTheSeedRule) {
  const Timetable tt(4, {0.0, 1200.0}, {7200.0, 8400.0});
  const std::vector<double> s = {0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0};
  EXPECT_EQ(tt.n_free(), 2);
  EXPECT_EQ(tt.all_times({3600.0, 6000.0}), s);
  const TimeWindows l = tt.windows(0, s), f = tt.windows(1, s);
  const TimeWindows l0 = TimeWindows::leader({0.0, 1200.0, 3600.0, 6000.0, 7200.0});
  const TimeWindows f0 = TimeWindows::follower(s);
  EXPECT_EQ(l.depart_s, l0.depart_s);
  EXPECT_EQ(l.arrive_s, l0.arrive_s);
  EXPECT_EQ(l.latest_s, l0.latest_s);
  EXPECT_EQ(l.earliest_s, l0.earliest_s);
  EXPECT_EQ(f.depart_s, f0.depart_s);
  EXPECT_EQ(f.arrive_s, f0.arrive_s);
  EXPECT_EQ(f.latest_s, f0.latest_s);
  EXPECT_EQ(f.earliest_s, f0.earliest_s);
}

TEST(Timetable, MiddleTrainHasLatestFromAheadAndEarliestFromBehind) {
  // 3 trains, 5 sections: pairs of 7 times, 3 free each.
  const Timetable tt(5, {0.0, 100.0, 200.0}, {1000.0, 1100.0, 1200.0});
  ASSERT_EQ(tt.n_free(), 6);
  const std::vector<double> x = {150.0, 300.0, 500.0, 250.0, 450.0, 700.0};
  const std::vector<double> all = tt.all_times(x);
  ASSERT_EQ(all.size(), 14u);
  EXPECT_EQ(tt.free_times(all), x);
  const TimeWindows b = tt.windows(1, all);
  EXPECT_EQ(b.depart_s, 100.0);
  EXPECT_EQ(b.arrive_s, 1100.0);
  // latest at x_j = s^1_j: s^1_1 = 200 (C departs), then 250, 450, 700
  EXPECT_EQ(b.latest_s[1], 200.0);
  EXPECT_EQ(b.latest_s[2], 250.0);
  EXPECT_EQ(b.latest_s[4], 700.0);
  // earliest at x_j = s^0_{j+1}: 150, 300, 500, then s^0_5 = 1000 (A arrives)
  EXPECT_EQ(b.earliest_s[1], 150.0);
  EXPECT_EQ(b.earliest_s[3], 500.0);
  EXPECT_EQ(b.earliest_s[4], 1000.0);
  EXPECT_TRUE(std::isinf(tt.windows(0, all).earliest_s[2]));
  EXPECT_TRUE(std::isinf(tt.windows(2, all).latest_s[2]));
  // Free time 4 is s^1_3: B's latest at x_3 and C's earliest at x_2.
  const auto e = tt.entries(4);
  EXPECT_EQ(e[0].train, 1);
  EXPECT_EQ(e[0].bound, BoundKind::kLatest);
  EXPECT_EQ(e[0].signal, 3);
  EXPECT_EQ(e[1].train, 2);
  EXPECT_EQ(e[1].bound, BoundKind::kEarliest);
  EXPECT_EQ(e[1].signal, 2);
  EXPECT_EQ(tt.windows(1, all).latest_s[3], x[4]);
  EXPECT_EQ(tt.windows(2, all).earliest_s[2], x[4]);
  EXPECT_FALSE(tt.ordered_after_previous(3));  // first free time of pair 1
  EXPECT_TRUE(tt.ordered_after_previous(4));
}

// --- k = 2 is the two-train problem ---

TEST(FleetProblem, TwoTrainFleetReproducesTheSeedOptimum) {
  const SeparationProblem two(app::line_of(app::default_scenario()));
  const SeparationProblem fleet(
      fleet_of(fleet_toml(kSeedSignals, {seed_train("leader", -1.0), seed_train("follower", 1200.0)})));
  ASSERT_TRUE(fleet.feasibility().ok) << fleet.feasibility().message;
  EXPECT_EQ(fleet.bounds().lower_s, two.bounds().lower_s);
  EXPECT_EQ(fleet.bounds().upper_s, two.bounds().upper_s);
  OuterSearchOptions o;
  const SearchSummary a = run_outer_search(two, o);
  const SearchSummary b = run_outer_search(fleet, o);
  ASSERT_TRUE(usable(b.status)) << b.message;
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.best.total_energy, b.best.total_energy);
  EXPECT_EQ(a.evaluations, b.evaluations);
  // docs/theory.md §7's seed optimum.
  EXPECT_CLOSE(b.best.total_energy, 9534.492560216, 1e-12);
  ASSERT_EQ(b.best.train_energy.size(), 2u);
  EXPECT_EQ(b.best.train_energy[0], b.best.leader_energy);
}

// --- fleets optimise to a certified optimum ---

void expect_certified_fleet(const std::string& toml, const std::string& strategy = "cobyla") {
  const SeparationProblem p(fleet_of(toml));
  ASSERT_TRUE(p.feasibility().ok) << p.feasibility().message;
  OuterSearchOptions o;
  o.strategy = strategy;
  const SearchSummary r = run_outer_search(p, o);
  ASSERT_TRUE(usable(r.status)) << r.message;
  EXPECT_TRUE(r.certificate.probe_ok) << r.certificate.short_report();
  EXPECT_LE(r.certificate.kkt_residual_rel, 1e-5) << r.certificate.short_report();
  EXPECT_LE(p.bound_violation_s(p.free_times(r.s)), 0.0);
  // Never below every train alone, never above the start, and the runs keep the rule.
  EXPECT_GE(r.best.total_energy, p.alone_energy() * (1.0 - 1e-12));
  const SeparationEvaluation start = p.evaluate(r.starts.front().x0);
  if (start.feasible) {
    EXPECT_LE(r.best.total_energy, start.total_energy);
  }
  double sum = 0.0;
  for (double e : r.best.train_energy) sum += e;
  EXPECT_CLOSE(r.best.total_energy, sum, 1e-14);
  expect_separated(p, r.best);
}

TEST(FleetProblem, ThreeHomogeneousSeedTrainsCertified) {
  expect_certified_fleet(
      fleet_toml(kSeedSignals, {seed_train("A", -1.0), seed_train("B", 1200.0), seed_train("C", 2400.0)}));
}

TEST(FleetProblem, ThreeMixedTrainsCertifiedByCobylaItself) {
  // Issue 15's case: 3 mixed trains, 8 sections; cobyla stops by its own test (the certificate).
  const SeparationProblem p(fleet_of(fleet_toml(kLine8, mixed(3, 215.0, 1350.0))));
  ASSERT_TRUE(p.feasibility().ok) << p.feasibility().message;
  const SearchSummary r = run_outer_search(p, OuterSearchOptions{});
  ASSERT_TRUE(usable(r.status)) << r.message;
  ASSERT_EQ(r.starts.size(), 1u);
  EXPECT_EQ(r.starts[0].nlopt_result, "certified") << r.message;
  EXPECT_TRUE(r.certificate.probe_ok);
  expect_separated(p, r.best);
  // The coordinate search, a different method, agrees on the optimum.
  OuterSearchOptions o;
  o.strategy = "coordinate";
  const SearchSummary c = run_outer_search(p, o);
  ASSERT_TRUE(usable(c.status)) << c.message;
  EXPECT_CLOSE(c.best.total_energy, r.best.total_energy, 1e-6);
}

TEST(FleetProblem, ThreeMixedTrainsCertifiedBySbplxItselfAtCobylasOptimum) {
  // Issue 15: sbplx, too, stops by its own test on the 3-train, 8-section case, and both
  // derivative-free methods end at the same optimum (1e-9 relative, the gap).
  const SeparationProblem p(fleet_of(fleet_toml(kLine8, mixed(3, 215.0, 1350.0))));
  const SearchSummary cobyla = run_outer_search(p, OuterSearchOptions{});
  OuterSearchOptions o;
  o.strategy = "sbplx";
  const SearchSummary sbplx = run_outer_search(p, o);
  ASSERT_TRUE(usable(cobyla.status)) << cobyla.message;
  ASSERT_TRUE(usable(sbplx.status)) << sbplx.message;
  ASSERT_EQ(sbplx.starts.size(), 1u);
  EXPECT_EQ(sbplx.starts[0].nlopt_result, "certified") << sbplx.message;
  EXPECT_TRUE(sbplx.certificate.probe_ok);
  expect_separated(p, sbplx.best);
  EXPECT_CLOSE(sbplx.best.total_energy, cobyla.best.total_energy, 1e-9);
}

TEST(FleetProblem, ThreeMixedTrainsCertifiedBySbplxFromRandomStarts) {
  // Issue 15: from random starts too (start 0 is the default start), sbplx stops by its own
  // test on the 3-train case, at the gradient method's optimum. (cobyla does not yet from
  // random starts: results/bench/outer-strategies.md says why.)
  const SeparationProblem p(fleet_of(fleet_toml(kLine8, mixed(3, 215.0, 1350.0))));
  OuterSearchOptions g;
  g.strategy = "lbfgs";
  const SearchSummary ref = run_outer_search(p, g);
  ASSERT_EQ(ref.status, SearchStatus::kConverged) << ref.message;
  ASSERT_TRUE(ref.certificate.probe_ok);
  OuterSearchOptions o;
  o.strategy = "sbplx";
  o.starts = 3;
  const SearchSummary r = run_outer_search(p, o);
  ASSERT_TRUE(usable(r.status)) << r.message;
  ASSERT_EQ(r.starts.size(), 3u);
  for (const StartResult& s : r.starts) {
    ASSERT_TRUE(s.feasible) << "start " << s.start_index << ": " << s.message;
    EXPECT_EQ(s.nlopt_result, "certified") << "start " << s.start_index << ": " << s.message;
    EXPECT_CLOSE(s.total_energy, ref.best.total_energy, 1e-9) << "start " << s.start_index;
    // The diagnosis the benchmark reports: time inside evaluations is part of the start's time.
    EXPECT_GT(s.evaluation_s, 0.0);
    EXPECT_LE(s.evaluation_s, s.wall_s);
    EXPECT_LE(s.unconverged_evaluations, s.infeasible_evaluations);
    EXPECT_LE(s.unconverged_s, s.evaluation_s);
  }
  expect_separated(p, r.best);
}

TEST(FleetProblem, SearchesThatCopyUnchangedTrainsReportAFullEvaluation) {
  // The NLopt searches re-solve only the trains a trial changes and copy the others from their
  // last feasible evaluation (SeparationProblem::evaluate_near): their result must be what a
  // full cold evaluation at the reported times gives, train by train and in the gradient.
  const SeparationProblem p(fleet_of(fleet_toml(kLine8, mixed(3, 215.0, 1350.0))));
  ASSERT_TRUE(p.feasibility().ok) << p.feasibility().message;
  for (const char* strategy : {"cobyla", "sbplx"}) {
    OuterSearchOptions o;
    o.strategy = strategy;
    const SearchSummary r = run_outer_search(p, o);
    ASSERT_TRUE(usable(r.status)) << strategy << ": " << r.message;
    ASSERT_GT(r.evaluations, 2) << strategy;  // a search, not just the start
    const SeparationEvaluation full = p.evaluate(p.free_times(r.s));
    ASSERT_TRUE(full.feasible) << full.message;
    ASSERT_EQ(full.train_energy.size(), r.best.train_energy.size());
    for (std::size_t i = 0; i < full.train_energy.size(); ++i) {
      EXPECT_CLOSE(r.best.train_energy[i], full.train_energy[i], 1e-10) << strategy << ", train " << i;
    }
    ASSERT_EQ(full.gradient.size(), r.best.gradient.size());
    for (std::size_t i = 0; i < full.gradient.size(); ++i) {
      EXPECT_NEAR(r.best.gradient[i], full.gradient[i], 1e-7) << strategy << ", free time " << i;
    }
  }
}

// Three of fleet-k8-n16's trains (T3-T5: bench/fleet/fleet-k8-n16.toml) on its 16-section line.
std::string three_of_fleet_k8_n16() {
  const std::vector<double> signals = {0,     2414,  5100,  7973,  9486,  11219, 13752, 16532, 18038,
                                       20026, 21664, 24446, 26770, 28354, 30542, 32302, 35035};
  return fleet_toml(signals, {{"T3", 0.9, 0.5, 0.007, 1e-4, 2e-5, -1.0, 1820.0},
                              {"T4", 1.1, 0.6, 0.009, 8e-5, 2.5e-5, 203.4, 1749.0},
                              {"T5", 1.0, 0.5, 0.006, 1e-4, 2e-5, 406.8, 1737.0}});
}

TEST(FleetProblem, FocusRoundsTakeCobylaPastTheKinkWhereItsOwnStopIs) {
  // Issue 15: on this case NLopt's COBYLA stops by xtol at a kink of J (two free times whose
  // one-sided slopes bracket 0) where the certificate fails: a KKT component of 8 % of the
  // prices and a probe that lowers J. The focus rounds (OuterSearchOptions::refocus) restart it
  // on the free times that certificate names and then on the whole subset again, until that no
  // longer lowers J: it must still stop by its own test, lower, and much closer to a gradient
  // method's optimum (lbfgs with its polish; measured 2026-12-22: 8.4e-3 J/kg above it without
  // the focus rounds, 2.0e-5 with them, the rest along the kink, where no coordinate move
  // lowers J).
  const SeparationProblem p(fleet_of(three_of_fleet_k8_n16()));
  ASSERT_TRUE(p.feasibility().ok) << p.feasibility().message;
  OuterSearchOptions o;
  o.refocus = false;
  const SearchSummary own = run_outer_search(p, o);
  ASSERT_EQ(own.status, SearchStatus::kConverged) << own.message;
  ASSERT_EQ(own.starts[0].nlopt_result, "xtol_reached") << own.message;
  EXPECT_EQ(own.starts[0].focus_rounds, 0);
  EXPECT_FALSE(own.certificate.probe_ok && own.certificate.kkt_residual_rel <= 1e-6)
      << own.certificate.short_report();

  const SearchSummary r = run_outer_search(p, OuterSearchOptions{});
  ASSERT_EQ(r.status, SearchStatus::kConverged) << r.message;
  EXPECT_GE(r.starts[0].focus_rounds, 1) << r.message;
  EXPECT_NE(r.message.find("focus rounds"), std::string::npos) << r.message;
  EXPECT_NE(r.starts[0].nlopt_result, "maxeval_reached");
  EXPECT_NE(r.starts[0].nlopt_result, "maxtime_reached");
  EXPECT_LT(r.best.total_energy, own.best.total_energy);
  EXPECT_LE(p.bound_violation_s(p.free_times(r.s)), 0.0);
  expect_separated(p, r.best);
  OuterSearchOptions g;
  g.strategy = "lbfgs";
  const SearchSummary ref = run_outer_search(p, g);
  ASSERT_TRUE(usable(ref.status)) << ref.message;
  const double gap_own = own.best.total_energy - ref.best.total_energy;
  const double gap = r.best.total_energy - ref.best.total_energy;
  EXPECT_GT(gap_own, 1e-6 * ref.best.total_energy);
  EXPECT_LT(std::abs(gap), 0.1 * gap_own) << "own stop " << gap_own << " J/kg above lbfgs, focus rounds " << gap;
}

TEST(FleetProblem, FourMixedTrainsCertified) { expect_certified_fleet(fleet_toml(kLine8, mixed(4, 215.0, 1350.0))); }

TEST(FleetProblem, FourHomogeneousTrainsCertified) {
  // The seed's trains every 1200 s and a fourth at 5400 s: B and C are middle trains with
  // windows from both sides, and couplings are active at the optimum.
  expect_certified_fleet(fleet_toml(kSeedSignals, {seed_train("A", -1.0), seed_train("B", 1200.0),
                                                   seed_train("C", 2400.0), seed_train("D", 5400.0)}));
}

// --- derivatives and evaluations ---

TEST(FleetProblem, GradientMatchesFiniteDifferences) {
  const SeparationProblem p(fleet_of(fleet_toml(kLine8, mixed(3, 215.0, 1350.0))));
  ASSERT_TRUE(p.feasibility().ok);
  const std::vector<double> x = p.default_start();
  const SeparationEvaluation e = p.evaluate(x);
  ASSERT_TRUE(e.feasible) << e.message;
  int compared = 0;
  for (int i = 0; i < p.n_free(); ++i) {
    const double h = 1e-3;
    std::vector<double> up = x, down = x;
    up[static_cast<std::size_t>(i)] += h;
    down[static_cast<std::size_t>(i)] -= h;
    if (p.bound_violation_s(up) > 0.0 || p.bound_violation_s(down) > 0.0) continue;
    const SeparationEvaluation a = p.evaluate(up), b = p.evaluate(down);
    if (!a.feasible || !b.feasible) continue;
    // Only where the active sets do not change across the step (J is C^1 there).
    const double right = (a.total_energy - e.total_energy) / h, left = (e.total_energy - b.total_energy) / h;
    if (std::abs(right - left) > 1e-3 * (std::abs(right) + 1e-3)) continue;
    EXPECT_CLOSE(e.gradient[static_cast<std::size_t>(i)], (a.total_energy - b.total_energy) / (2 * h), 1e-4, 1e-7)
        << "free time " << i;
    ++compared;
  }
  EXPECT_GE(compared, p.n_free() / 3) << "too few smooth points to compare";
  // And it is the sum of the two trains' sensitivities (Timetable::gradient).
  for (int i = 0; i < p.n_free(); ++i) {
    const auto en = p.timetable().entries(i);
    const double want = Timetable::sensitivity(e.trains[static_cast<std::size_t>(en[0].train)], en[0]) +
                        Timetable::sensitivity(e.trains[static_cast<std::size_t>(en[1].train)], en[1]);
    EXPECT_EQ(e.gradient[static_cast<std::size_t>(i)], want);
  }
}

TEST(FleetProblem, PartialResolveIsBitIdenticalToAFullEvaluation) {
  const SeparationProblem p(fleet_of(fleet_toml(kLine8, mixed(4, 215.0, 1350.0))));
  ASSERT_TRUE(p.feasibility().ok);
  const std::vector<double> x = p.default_start();
  const SeparationEvaluation base = p.evaluate(x);
  ASSERT_TRUE(base.feasible);
  for (int i : {0, 7, p.n_free() - 1}) {
    std::vector<double> y = x;
    y[static_cast<std::size_t>(i)] += 0.25;
    const SeparationEvaluation full = p.evaluate(y);
    const SeparationEvaluation near = p.evaluate_near(y, base, /*warm=*/false);
    ASSERT_EQ(near.feasible, full.feasible);
    EXPECT_EQ(near.total_energy, full.total_energy);
    EXPECT_EQ(near.gradient, full.gradient);
    EXPECT_EQ(near.train_energy, full.train_energy);
    for (int t = 0; t < p.n_trains(); ++t) {
      EXPECT_EQ(near.trains[static_cast<std::size_t>(t)].signal_times_s, full.trains[static_cast<std::size_t>(t)].signal_times_s);
    }
    // Only the two trains the free time enters differ from the base.
    const auto touched = p.timetable().trains_of(i);
    for (int t = 0; t < p.n_trains(); ++t) {
      if (t == touched[0] || t == touched[1]) continue;
      EXPECT_EQ(near.trains[static_cast<std::size_t>(t)].energy, base.trains[static_cast<std::size_t>(t)].energy);
    }
  }
}

TEST(FleetProblem, SubplexRestartsWithTheLastRunsProgressFirst) {
  // Issue 15: Subplex visits its variables in order of their progress in its last cycle, and on
  // its first cycle (no progress yet, all tie) in their order. A restart after an enlargement
  // keeps that: NLopt's variables are ordered by how far each moved time went in the run
  // before (seconds), ties and unmoved ones in increasing order; times outside index are
  // ignored.
  const std::vector<int> index = {3, 5, 6, 9, 12};
  std::vector<double> progress_s(13, 0.0);
  progress_s[4] = 7.0;    // not moved: no position
  progress_s[6] = -2.0;   // position 2
  progress_s[9] = 2.0;    // position 3: the same |progress|, after 2
  progress_s[12] = 0.5;   // position 4
  EXPECT_EQ(outer::detail::subplex_variable_order(index, progress_s), (std::vector<int>{2, 3, 4, 0, 1}));
  // No progress (the first run): the subspace's own order.
  EXPECT_EQ(outer::detail::subplex_variable_order(index, std::vector<double>(13, 0.0)),
            (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(outer::detail::subplex_variable_order({}, progress_s).empty());
}

TEST(FleetProblem, UnitBoxPointsAreFeasible) {
  // Every point a bound-only strategy tries: the unit box maps onto the coupled feasible set.
  const SeparationProblem p(fleet_of(fleet_toml(kLine8, mixed(4, 215.0, 1350.0))));
  ASSERT_TRUE(p.feasibility().ok);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double gap = 1e-3;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<double> u(static_cast<std::size_t>(p.n_free()));
    // The corners too (every train on a bound: within round-off of the constraints); the
    // inner solves only inside, where the random starts draw (5..95 %).
    for (double& v : u) v = trial == 0 ? 0.0 : trial == 1 ? 1.0 : 0.05 + 0.9 * unit(rng);
    const std::vector<double> x = outer::detail::unit_box_to_times(p, u, gap);
    EXPECT_LE(p.bound_violation_s(x), 1e-9) << "trial " << trial;
    if (trial >= 2 && trial < 5) {
      // Inside the exact bounds no train is infeasible (the inner solver may still fail to
      // converge on a nearly degenerate window: that is its robustness, not the bounds').
      const SeparationEvaluation e = p.evaluate(x);
      for (std::size_t t = 0; t < e.trains.size(); ++t) {
        const Strategy& st = e.trains[t];
        // The ranges contain the speed coupling of a middle train (an earliest time that
        // forces a least speed after a latest time, SpeedCoupling) as well.
        EXPECT_NE(st.status, SolveStatus::kInfeasible) << "trial " << trial << ": " << e.message;
      }
    }
    const std::vector<double> back = outer::detail::times_to_unit_box(p, x, gap);
    if (trial >= 2) {
      for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(back[i], u[i], 1e-6);
    }
  }
  // The chain rule of the map (with the coupling's dependencies) against differences of J.
  std::vector<double> u(static_cast<std::size_t>(p.n_free()), 0.5);
  const SeparationEvaluation e = p.evaluate(outer::detail::unit_box_to_times(p, u, gap));
  ASSERT_TRUE(e.feasible) << e.message;
  int compared = 0;
  const std::vector<double> g = outer::detail::unit_box_gradient(p, u, e.gradient, gap);
  for (std::size_t i = 0; i < u.size(); i += 4) {
    std::vector<double> up = u, down = u;
    up[i] += 1e-5;
    down[i] -= 1e-5;
    const SeparationEvaluation a = p.evaluate(outer::detail::unit_box_to_times(p, up, gap));
    const SeparationEvaluation b = p.evaluate(outer::detail::unit_box_to_times(p, down, gap));
    if (!a.feasible || !b.feasible) continue;
    ++compared;
    EXPECT_CLOSE(g[i], (a.total_energy - b.total_energy) / 2e-5, 1e-3, 1e-6) << "u_" << i;
  }
  EXPECT_GE(compared, 3);
}

TEST(FleetProblem, SpeedCouplingCutAgreesWithTheInnerSolver) {
  // The cut of the speed coupling (docs/fleet.md §3) against the inner solver's own verdict on
  // the middle train with just the two windows: a latest time 10 ms inside the cut is met
  // (optimal), 10 ms outside it is refused (infeasible, at that latest time). And the inverse
  // cut gives back the earliest time.
  const SeparationProblem p(fleet_of(fleet_toml(kLine8, mixed(4, 215.0, 1350.0))));
  ASSERT_TRUE(p.feasibility().ok) << p.feasibility().message;
  ASSERT_FALSE(p.speed_couplings().empty());
  const SingleTrainSolver solver;
  const int n = p.n_sections();
  int checked = 0;
  for (const SpeedCoupling& c : p.speed_couplings()) {
    const FleetTrain& t = p.fleet().trains[static_cast<std::size_t>(c.train)];
    const double e = c.earliest >= 0 ? p.bounds().upper_s[static_cast<std::size_t>(c.earliest)] : c.earliest_s;
    const double cut = p.speed_cut_latest_lower_s(c, e) - 1e-3;  // without the margin
    if (!std::isfinite(cut)) continue;
    const double l_min = t.depart_s + p.fastest(c.train).signal_times_s[static_cast<std::size_t>(c.jp)];
    if (!(cut > l_min + 1.0)) continue;  // the fastest run's bound, not this one, decides
    EXPECT_CLOSE(p.speed_cut_earliest_upper_s(c, cut + 1e-3), e, 1e-9, 1e-6) << c.jp << " " << c.j;
    for (const double delta : {+0.01, -0.01}) {
      TimeWindows w = TimeWindows::unconstrained(n, t.depart_s, t.arrive_s());
      w.latest_s[static_cast<std::size_t>(c.jp)] = cut + delta;
      w.earliest_s[static_cast<std::size_t>(c.j)] = e;
      const Strategy s = solver.solve(t.train, p.fleet().track, w);
      if (delta > 0.0) {
        EXPECT_NE(s.status, SolveStatus::kInfeasible) << "x_" << c.jp << " by " << w.latest_s[c.jp] << ": " << s.message;
      } else {
        ASSERT_EQ(s.status, SolveStatus::kInfeasible) << "x_" << c.jp << " by " << w.latest_s[c.jp];
        EXPECT_EQ(s.violation.signal, c.jp);
        EXPECT_EQ(s.violation.bound, BoundKind::kLatest);
        EXPECT_NEAR(s.violation.seconds, 0.01, 1e-6);
      }
      if (delta > 0.0 && s.ok()) {
        // And the solution meets both windows.
        EXPECT_LE(s.signal_times_s[static_cast<std::size_t>(c.jp)], w.latest_s[c.jp] + 1e-6);
        EXPECT_GE(s.signal_times_s[static_cast<std::size_t>(c.j)], e - 1e-6);
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 10);  // 19 of the 27 where it can bind
  // Two trains: no middle train, no speed coupling (the two-train problem is unchanged).
  const SeparationProblem two(fleet_of(fleet_toml(kLine8, mixed(2, 215.0, 1350.0))));
  ASSERT_TRUE(two.feasibility().ok);
  EXPECT_TRUE(two.speed_couplings().empty());
}

TEST(FleetProblem, BoundsAreTheCoupledRanges) {
  // Each bound is attained: setting a free time to its bound extends to a point inside all
  // constraints (the closure is exact), and a step past it leaves the feasible set.
  const SeparationProblem p(fleet_of(fleet_toml(kLine8, mixed(3, 215.0, 1350.0))));
  ASSERT_TRUE(p.feasibility().ok);
  const FreeBounds& b = p.bounds();
  for (int i = 0; i < p.n_free(); ++i) {
    for (double target : {b.lower_s[static_cast<std::size_t>(i)], b.upper_s[static_cast<std::size_t>(i)]}) {
      std::vector<double> x(static_cast<std::size_t>(p.n_free()), 0.0);
      std::vector<char> assigned(x.size(), 0);
      x[static_cast<std::size_t>(i)] = target;
      assigned[static_cast<std::size_t>(i)] = 1;
      for (int v = 0; v < p.n_free(); ++v) {
        if (v == i) continue;
        const FreeRange r = p.coupling_range(v, x, assigned);
        const double lo = std::max(b.lower_s[static_cast<std::size_t>(v)], r.lower_s);
        const double hi = std::min(b.upper_s[static_cast<std::size_t>(v)], r.upper_s);
        ASSERT_LE(lo, hi + 1e-9) << "free time " << v << " after fixing " << i;
        x[static_cast<std::size_t>(v)] = 0.5 * (lo + hi);
        assigned[static_cast<std::size_t>(v)] = 1;
      }
      EXPECT_LE(p.bound_violation_s(x), 1e-9) << "free time " << i << " at " << target;
    }
  }
}

// --- impossible fleets ---

TEST(FleetProblem, ImpossibleMiddleTrainIsNamed) {
  // B is slow: between A ahead and C close behind it cannot make x_1 in time.
  std::vector<TrainSpec> t = mixed(3, 215.0, 1350.0);
  t[1].power = 0.5;
  t[2].depart = t[1].depart + 205.0;
  const SeparationProblem p(fleet_of(fleet_toml(kLine8, t)));
  EXPECT_FALSE(p.feasibility().ok);
  const std::string& m = p.feasibility().message;
  EXPECT_NE(m.find("'B'"), std::string::npos) << m;
  EXPECT_NE(m.find("x_1"), std::string::npos) << m;
  EXPECT_NE(m.find("missed by"), std::string::npos) << m;
  const SearchSummary r = run_outer_search(p, OuterSearchOptions{});
  EXPECT_EQ(r.status, SearchStatus::kInfeasible);
}

TEST(FleetProblem, MiddleTrainWindowReportGivesItsSeconds) {
  // The README's example: C departs at 2300 s, before B can have left section 1 (B may enter it
  // only after A has passed x_2: A's fastest run there, plus the 1 ms margins).
  const SeparationProblem p(fleet_of(
      fleet_toml(kSeedSignals, {seed_train("A", -1.0), seed_train("B", 1200.0), seed_train("C", 2300.0)})));
  ASSERT_FALSE(p.feasibility().ok);
  const double earliest = p.fastest(0).signal_times_s[2] + 2e-3;
  char want[300];
  std::snprintf(want, sizeof want,
                "train 'B' (between 'A' and 'C') cannot pass x_1 in its window: after its earliest times it "
                "passes x_1 at the earliest at %.6g s, but must have passed it by %.6g s (missed by %.6g s)",
                earliest, 2300.0 - 1e-3, earliest - 2300.0 + 1e-3);
  EXPECT_EQ(p.feasibility().message, want);
}

TEST(FleetProblem, CouplingInfeasibilityNamesTrainSignalAndSeconds) {
  // C departs only 1 s after B would have to pass x_1: B's window at x_1 is empty.
  const SeparationProblem p(fleet_of(
      fleet_toml(kSeedSignals, {seed_train("A", -1.0), seed_train("B", 1200.0), seed_train("C", 1201.0)})));
  ASSERT_FALSE(p.feasibility().ok);
  const std::string& m = p.feasibility().message;
  EXPECT_NE(m.find("B"), std::string::npos) << m;
  EXPECT_NE(m.find("x_1"), std::string::npos) << m;
}

// --- scenarios ---

TEST(FleetScenario, ParsesTrainsInRunningOrder) {
  const app::Scenario sc = app::parse_scenario(fleet_toml(kLine8, mixed(3, 215.0, 1350.0)), "t");
  ASSERT_EQ(sc.n_trains(), 3);
  EXPECT_EQ(sc.trains[0].name, "A");
  EXPECT_EQ(sc.trains[0].depart_s, 0.0);
  EXPECT_EQ(sc.trains[2].depart_s, 430.0);
  EXPECT_EQ(sc.trains[1].train.power_w_per_kg, 1.2);
  EXPECT_FALSE(sc.two_train());
  // The shorthand is the fleet of two named leader and follower.
  const app::Scenario two = app::default_scenario();
  ASSERT_EQ(two.n_trains(), 2);
  EXPECT_EQ(two.trains[1].name, "follower");
  EXPECT_EQ(two.trains[1].depart_s, two.follower_depart_s);
  EXPECT_TRUE(two.two_train());
}

TEST(FleetScenario, BadFleetInputIsNamed) {
  const std::vector<TrainSpec> ok = mixed(3, 215.0, 1350.0);
  auto with = [&](auto change) {
    std::vector<TrainSpec> t = ok;
    change(t);
    return scenario_error(fleet_toml(kLine8, t));
  };
  EXPECT_NE(with([](auto& t) { t[1].depart = -1.0; }).find("missing required key 'train[1].depart'"), std::string::npos);
  EXPECT_NE(with([](auto& t) { t[2].depart = 100.0; }).find("train[2].depart = 100: must be after train[1].depart = 215"),
            std::string::npos);
  EXPECT_NE(with([](auto& t) { t[2].name = "A"; }).find("train[2].name = \"A\": the name is used"), std::string::npos);
  EXPECT_NE(with([](auto& t) { t[1].name = "b c"; }).find("train[1].name = \"b c\""), std::string::npos);
  EXPECT_NE(with([](auto& t) { t[1].power = 500.0; }).find("train[1].power = 500"), std::string::npos);
  EXPECT_NE(with([](auto& t) { t[2].journey = -5.0; }).find("train[2].journey_time = -5"), std::string::npos);
  EXPECT_NE(scenario_error(fleet_toml(kLine8, {ok[0]})).find("[[train]] has 1 entry, a fleet needs at least 2"),
            std::string::npos);
  EXPECT_NE(scenario_error(fleet_toml(kLine8, ok, "[leader]\npower = 1\n")).find("both given"), std::string::npos);
  EXPECT_NE(scenario_error(fleet_toml(kLine8, ok, "[times]\ns = [0]\n")).find("times.s is the two-train form"),
            std::string::npos);
  EXPECT_NE(scenario_error(fleet_toml(kLine8, ok, "[times]\npairs = [[0]]\n")).find("times.pairs has 1 entries, expected 2"),
            std::string::npos);
  EXPECT_NE(scenario_error(fleet_toml(kLine8, ok, "[times]\npairs = [[0, 215, 300, 400, 500, 600, 700, 800, 1350, 1565], [0]]\n"))
                .find("times.pairs[1] has 1 entries, expected 10"),
            std::string::npos);
  EXPECT_NE(scenario_error(fleet_toml(kLine8, ok,
                                      "[times]\npairs = [[0, 215, 300, 400, 500, 600, 700, 800, 1350, 1565],"
                                      " [215, 431, 500, 600, 700, 800, 900, 1000, 1565, 1780]]\n"))
                .find("times.pairs[1][1] = 431: must equal train[2].depart = 430"),
            std::string::npos);
}

TEST(FleetScenario, GivenPairTimesAreEvaluated) {
  const std::string toml = fleet_toml(kLine8, mixed(3, 215.0, 1350.0));
  const SeparationProblem p(fleet_of(toml));
  const std::vector<double> x = p.default_start();
  const std::vector<std::vector<double>> pairs = p.timetable().split_pairs(p.full_times(x));
  std::ostringstream t;
  t.precision(17);
  t << "[times]\npairs = [";
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    t << (q ? ", [" : "[");
    for (std::size_t j = 0; j < pairs[q].size(); ++j) t << (j ? ", " : "") << pairs[q][j];
    t << "]";
  }
  t << "]\n";
  const app::Scenario sc = app::parse_scenario(toml + t.str(), "t");
  ASSERT_TRUE(sc.pair_times.has_value());
  const SeparationEvaluation a = p.evaluate(x);
  const SeparationEvaluation b = p.evaluate_full(p.timetable().join_pairs(*sc.pair_times));
  EXPECT_EQ(a.total_energy, b.total_energy);
  // `ttsep solve` solves each train at those times: the same energies.
  std::ostringstream out, err;
  // (solve reads files; the energies are checked through the same windows here)
  for (int i = 0; i < p.n_trains(); ++i) {
    const Strategy s = SingleTrainSolver().solve(sc.trains[static_cast<std::size_t>(i)].train, sc.track,
                                                 p.timetable().windows(i, b.s));
    EXPECT_EQ(s.energy, b.trains[static_cast<std::size_t>(i)].energy);
  }
}

// --- the evaluation's thread pool ---

TEST(ThreadPool, RunsEveryIndexOnceFromSeveralCallers) {
  ThreadPool pool(3);
  std::vector<std::thread> callers;
  std::atomic<int> bad{0};
  for (int c = 0; c < 4; ++c) {
    callers.emplace_back([&] {
      for (int round = 0; round < 50; ++round) {
        std::vector<int> hits(17, 0);
        pool.run(17, [&](int i) { ++hits[static_cast<std::size_t>(i)]; });
        for (int h : hits) bad += h != 1;
      }
    });
  }
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(bad.load(), 0);
  EXPECT_THROW(pool.run(3, [](int i) {
    if (i == 1) throw std::runtime_error("x");
  }),
               std::runtime_error);
}

}  // namespace
