// The outer search (outer/): the separation problem's gradient, bounds and infeasibility
// reports, the strategies' optima and certificates, multi-start reproducibility.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/import_command.hpp"
#include "app/optimize_command.hpp"
#include "app/scenario.hpp"
#include "expect_close.hpp"
#include "random_trains.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "outer/local_search.hpp"
#include "outer/outer_search.hpp"
#include "outer/progress_sink.hpp"
#include "outer/separation_problem.hpp"
#include "outer/algorithm_registry.hpp"
#include "outer/terminal_progress_sink.hpp"

namespace {

using namespace ttsep;
using namespace ttsep::outer;

TwoTrainLine seed_line() { return app::line_of(app::default_scenario()); }

const SeparationProblem& seed_problem() {
  static const SeparationProblem problem(seed_line());
  return problem;
}

SearchSummary search(const SeparationProblem& p, const std::string& strategy, int max_evals = 2000,
                     ProgressSink* sink = nullptr) {
  OuterSearchOptions o;
  o.strategy = strategy;
  o.max_evals = max_evals;
  return run_outer_search(p, o, sink);
}

TEST(SeparationProblem, SeedIsFeasibleWithOrderedBounds) {
  const SeparationProblem& p = seed_problem();
  ASSERT_TRUE(p.feasibility().ok) << p.feasibility().message;
  ASSERT_EQ(p.n_free(), 2);
  const FreeBounds& b = p.bounds();
  for (int i = 0; i < 2; ++i) EXPECT_LT(b.lower_s[i], b.upper_s[i]);
  EXPECT_LT(b.lower_s[0], b.lower_s[1]);
  EXPECT_LT(b.upper_s[0], b.upper_s[1]);
  // The leader's fastest run bounds s_j from below, the follower's latest run from above.
  EXPECT_CLOSE(b.lower_s[0], p.leader_fastest().signal_times_s[2] + 1e-3, 1e-12);
  const double s_end = p.line().follower_arrive_s();
  const auto& tau2 = p.follower_fastest().signal_times_s;
  EXPECT_CLOSE(b.upper_s[1], s_end - tau2[4] + tau2[2] - 1e-3, 1e-12);
}

TEST(SeparationProblem, SeedTimetableEnergyMatchesTheory) {
  const SeparationEvaluation e = seed_problem().evaluate({3600.0, 6000.0});
  ASSERT_TRUE(e.feasible) << e.message;
  EXPECT_CLOSE(e.leader_energy, 4334.387, 0.0, 1e-3);
  EXPECT_CLOSE(e.follower_energy, 5414.535, 0.0, 1e-3);
  EXPECT_CLOSE(e.total_energy, e.leader_energy + e.follower_energy, 1e-15);
}

TEST(SeparationProblem, DefaultStartIsFeasibleAndIncreasing) {
  const SeparationProblem& p = seed_problem();
  const std::vector<double> x0 = p.default_start();
  ASSERT_EQ(x0.size(), 2u);
  EXPECT_LE(p.bound_violation_s(x0), 0.0);
  EXPECT_LT(x0[0], x0[1]);
  EXPECT_TRUE(p.evaluate(x0).feasible);
}

// dJ/ds_j from the sensitivities against central differences of J_1 + J_2.
TEST(SeparationProblem, GradientMatchesCentralDifferences) {
  const SeparationProblem& p = seed_problem();
  const std::vector<std::vector<double>> points = {
      p.default_start(), {3600.0, 6000.0}, {3000.0, 5500.0}, {4000.0, 6500.0}};
  const double h = 0.05;  // seconds
  for (const std::vector<double>& x : points) {
    const SeparationEvaluation e = p.evaluate(x);
    ASSERT_TRUE(e.feasible) << e.message;
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::vector<double> up = x, down = x;
      up[i] += h;
      down[i] -= h;
      const SeparationEvaluation eu = p.evaluate(up), ed = p.evaluate(down);
      ASSERT_TRUE(eu.feasible && ed.feasible);
      const double fd = (eu.total_energy - ed.total_energy) / (2.0 * h);
      EXPECT_CLOSE(e.gradient[i], fd, 1e-4, 1e-6) << "at s_" << i + 2 << " = " << x[i];
    }
  }
}

TEST(SeparationProblem, InfeasibleTimesAreReportedNotPriced) {
  const SeparationProblem& p = seed_problem();
  // s_2 before the leader can possibly reach x_2.
  const double early = p.leader_fastest().signal_times_s[2] - 100.0;
  const SeparationEvaluation e = p.evaluate({early, 6000.0});
  EXPECT_FALSE(e.feasible);
  EXPECT_GT(e.violation_s, 0.0);
  EXPECT_EQ(e.total_energy, 0.0);
  EXPECT_NE(e.message.find("leader"), std::string::npos) << e.message;
  EXPECT_GT(p.bound_violation_s({early, 6000.0}), 99.0);
}

TEST(SeparationProblem, InfeasibleScenarioGivesAClearError) {
  TwoTrainLine line = seed_line();
  line.leader_journey_s = 3000.0;  // far shorter than the fastest run over 144 km
  const SeparationProblem p(line);
  EXPECT_FALSE(p.feasibility().ok);
  EXPECT_NE(p.feasibility().message.find("leader: journey_time 3000"), std::string::npos)
      << p.feasibility().message;
  const SearchSummary r = search(p, "cobyla");
  EXPECT_EQ(r.status, SearchStatus::kInfeasible);
  EXPECT_FALSE(usable(r.status));
  EXPECT_TRUE(r.s.empty());
  EXPECT_NE(r.message.find("fastest run"), std::string::npos) << r.message;

  TwoTrainLine tight = seed_line();
  tight.follower_depart_s = 60.0;  // the leader cannot have passed x_1 by then
  const SeparationProblem q(tight);
  EXPECT_FALSE(q.feasibility().ok);
  EXPECT_NE(q.feasibility().message.find("x_1"), std::string::npos) << q.feasibility().message;
}

// A warm start changes the work, never the answer. On bench/scenarios/line16-tight.toml the
// follower's solve at B restarted from A (two points DIRECT-L evaluated in turn) did not
// converge where the cold solve is optimal; the evaluation must still be feasible and equal.
TEST(SeparationProblem, WarmStartNeverChangesTheAnswer) {
  const app::Scenario sc = app::parse_scenario(R"toml(name = "line16-tight"
[track]
signals = [0, 2371, 4607, 7489, 9467, 11572, 14534, 17243, 19757, 21433, 23097, 25282, 28041, 29990, 32143, 34190, 35729]
[leader]
power = 0.94
brake = 0.52
resistance = [0.0062, 0.000103, 1.82e-05]
journey_time = 1789
[follower]
power = 1.18
brake = 0.57
resistance = [0.0109, 6.8e-05, 2.78e-05]
depart = 199
journey_time = 1707
)toml", "line16-tight");
  const SeparationProblem p(app::line_of(sc));
  const std::vector<double> a = app::parse_times_list("0,199,487.77776946644542,631.54733482827305,764.26039640058639,869.33853220515834,961.43527405405507,1127.725785640733,1192.1461682068671,1267.914068365676,1334.519972294572,1396.141400900126,1463.8950009852347,1544.1123050298706,1616.7960880762982,1689.002113123066,1789,1906");
  const std::vector<double> b = app::parse_times_list("0,199,487.77776946644542,631.54733482827305,764.26039640058639,869.33853220515834,961.43527405405507,1061.2099810060618,1158.8882658895313,1312.8823514186595,1357.0041138210636,1407.3834716633719,1469.5160363668574,1546.922822720682,1618.201346921704,1689.704742545769,1789,1906");
  const SeparationEvaluation at_a = p.evaluate_full(a);
  ASSERT_TRUE(at_a.feasible) << at_a.message;
  const SeparationProblem::WarmStarts warm{at_a.leader.warm_start, at_a.follower.warm_start};
  const SeparationEvaluation cold = p.evaluate_full(b);
  const SeparationEvaluation hot = p.evaluate_full(b, &warm);
  ASSERT_TRUE(cold.feasible) << cold.message;
  ASSERT_TRUE(hot.feasible) << hot.message;
  EXPECT_CLOSE(hot.total_energy, cold.total_energy, 1e-10);
}

TEST(UnitBoxTransformation, RoundTripAndChainRule) {
  const SeparationProblem& p = seed_problem();
  const double gap = 1e-3;
  const std::vector<double> u = {0.3, 0.6};
  const std::vector<double> x = outer::detail::unit_box_to_times(p, u, gap);
  EXPECT_LE(p.bound_violation_s(x), 0.0);
  EXPECT_LT(x[0], x[1]);
  const std::vector<double> back = outer::detail::times_to_unit_box(p, x, gap);
  for (int i = 0; i < 2; ++i) EXPECT_CLOSE(back[i], u[i], 1e-12, 1e-14);
  const SeparationEvaluation e = p.evaluate(x);
  ASSERT_TRUE(e.feasible);
  const std::vector<double> g = outer::detail::unit_box_gradient(p, u, e.gradient, gap);
  for (int i = 0; i < 2; ++i) {
    std::vector<double> up = u, down = u;
    const double h = 1e-5;
    up[i] += h;
    down[i] -= h;
    const double fd = (p.evaluate(outer::detail::unit_box_to_times(p, up, gap)).total_energy -
                       p.evaluate(outer::detail::unit_box_to_times(p, down, gap)).total_energy) /
                      (2.0 * h);
    EXPECT_CLOSE(g[i], fd, 1e-4, 1e-3);
  }
}

TEST(OuterSearchOptions, ValidateNamesTheOption) {
  OuterSearchOptions o;
  EXPECT_EQ(o.validate(), "");
  o.strategy = "simplex";
  EXPECT_NE(o.validate().find("strategy 'simplex' is unknown"), std::string::npos);
  EXPECT_NE(o.validate().find("cobyla"), std::string::npos);
  o = {};
  o.starts = 0;
  EXPECT_NE(o.validate().find("starts = 0"), std::string::npos);
  o = {};
  o.max_evals = 0;
  EXPECT_NE(o.validate().find("max_evals"), std::string::npos);
  o = {};
  o.restart_step_rel = 0.0;
  EXPECT_NE(o.validate().find("restart_step_rel = 0"), std::string::npos) << o.validate();
  OuterSearchOptions bad;
  bad.strategy = "x";
  const SearchSummary r = run_outer_search(seed_problem(), bad);
  EXPECT_EQ(r.status, SearchStatus::kInvalidInput);
}

TEST(StrategyRegistry, HasTheRequiredStrategies) {
  for (const char* name : {"cobyla", "sbplx", "bobyqa", "neldermead", "praxis", "direct-l", "crs2",
                           "slsqp", "mma", "lbfgs", "coordinate"}) {
    EXPECT_NE(find_algorithm(name), nullptr) << name;
  }
  EXPECT_EQ(find_algorithm("nope"), nullptr);
  EXPECT_EQ(algorithm_registry().front().name, "cobyla");
}

// The two strategies the user asked for reach the same optimum, certified.
TEST(OuterSearch, CobylaAndSbplxAgreeAndAreCertified) {
  const SearchSummary a = search(seed_problem(), "cobyla");
  const SearchSummary b = search(seed_problem(), "sbplx");
  ASSERT_EQ(a.status, SearchStatus::kConverged) << a.short_report();
  ASSERT_EQ(b.status, SearchStatus::kConverged) << b.short_report();
  EXPECT_CLOSE(a.best.total_energy, b.best.total_energy, 1e-8);
  for (const SearchSummary* r : {&a, &b}) {
    EXPECT_TRUE(r->certificate.computed);
    EXPECT_LT(r->certificate.kkt_residual_rel, 1e-5) << r->short_report();
    EXPECT_TRUE(r->certificate.probe_ok) << r->short_report();
    EXPECT_GT(r->certificate.probes, 0);
    ASSERT_EQ(r->s.size(), 6u);
    for (std::size_t j = 0; j + 1 < r->s.size(); ++j) EXPECT_LT(r->s[j], r->s[j + 1]);
    EXPECT_LT(r->best.total_energy, 9748.92);  // below the scenario's timetable
  }
  // The separation binds at both free times: the leader's and follower's prices cancel.
  for (int j = 2; j <= 3; ++j) {
    const double l = a.best.leader.d_energy_d_latest[j];
    const double f = a.best.follower.d_energy_d_earliest[j - 1];
    EXPECT_LT(l, -0.01);
    EXPECT_GT(f, 0.01);
    EXPECT_CLOSE(-l, f, 1e-5);
  }
}

// No strategy beats the certified optimum, and the local ones all reach it.
TEST(OuterSearch, NoStrategyBeatsTheOptimum) {
  const SearchSummary ref = search(seed_problem(), "lbfgs");
  ASSERT_EQ(ref.status, SearchStatus::kConverged) << ref.short_report();
  for (const AlgorithmInfo& s : algorithm_registry()) {
    const SearchSummary r = search(seed_problem(), s.name, s.global ? 60 : 2000);
    ASSERT_TRUE(usable(r.status)) << s.name << ": " << r.short_report();
    EXPECT_GE(r.best.total_energy, ref.best.total_energy * (1.0 - 1e-10)) << s.name;
    if (!s.global) {
      EXPECT_CLOSE(r.best.total_energy, ref.best.total_energy, 1e-8) << s.name;
      EXPECT_EQ(r.status, SearchStatus::kConverged) << s.name;
    }
  }
}

TEST(OuterSearch, MultiStartIsIndependentOfThreadCount) {
  OuterSearchOptions o;
  o.strategy = "cobyla";
  o.starts = 5;
  o.threads = 1;
  const SearchSummary one = run_outer_search(seed_problem(), o);
  o.threads = 3;
  const SearchSummary three = run_outer_search(seed_problem(), o);
  ASSERT_TRUE(usable(one.status));
  EXPECT_EQ(one.threads_used, 1);
  EXPECT_EQ(three.threads_used, 3);
  EXPECT_EQ(one.s, three.s);
  EXPECT_EQ(one.best.total_energy, three.best.total_energy);
  EXPECT_EQ(one.best_start, three.best_start);
  EXPECT_EQ(one.evaluations, three.evaluations);
  ASSERT_EQ(one.starts.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(one.starts[k].x0, three.starts[k].x0);
    EXPECT_EQ(one.starts[k].x, three.starts[k].x);
    EXPECT_EQ(one.starts[k].evaluations, three.starts[k].evaluations);
  }
  // Different starts, one optimum.
  EXPECT_NE(one.starts[0].x0, one.starts[1].x0);
  for (const StartResult& s : one.starts) {
    ASSERT_TRUE(s.feasible);
    EXPECT_CLOSE(s.total_energy, one.best.total_energy, 1e-8) << "start " << s.start_index;
  }
}

TEST(OuterSearch, RandomStrategyIsReproducible) {
  OuterSearchOptions o;
  o.strategy = "crs2";
  o.max_evals = 25;
  o.starts = 2;
  o.threads = 2;
  const SearchSummary a = run_outer_search(seed_problem(), o);
  o.threads = 1;
  const SearchSummary b = run_outer_search(seed_problem(), o);
  ASSERT_TRUE(usable(a.status)) << a.short_report();
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(OuterSearch, ProgressEventsMatchEvaluations) {
  RecordingProgressSink sink;
  const SearchSummary r = search(seed_problem(), "cobyla", 2000, &sink);
  ASSERT_TRUE(usable(r.status));
  const std::vector<ProgressEvent> events = sink.progress();
  ASSERT_EQ(static_cast<std::int64_t>(events.size()), r.evaluations);
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].evaluation, static_cast<std::int64_t>(i) + 1);
    EXPECT_EQ(events[i].s.size(), 6u);
  }
  EXPECT_EQ(events.back().best_total_energy, r.best.total_energy);
  ASSERT_EQ(sink.results().size(), 1u);
  EXPECT_EQ(sink.results().front().total_energy, r.best.total_energy);
  EXPECT_FALSE(sink.results().front().leader_profile.x_m.empty());
}

// The terminal progress on a fake clock: events every 1/8 s (exact in binary), J falling by
// 1/8 J/kg per evaluation from 1100 towards the bound 1000.
struct FakeRun {
  double now_s = 50.0;  // the clock; the sink starts here
  std::ostringstream out;
  TerminalProgressSink sink;
  explicit FakeRun(TerminalProgressOptions o) : sink(o, out, [this] { return now_s; }) {}
  void evaluations(int from, int to) {
    for (int i = from; i <= to; ++i) {
      now_s = 50.0 + 0.125 * i;
      ProgressEvent e;
      e.evaluation = i;
      e.has_best = i >= 3;
      e.best_total_energy = e.has_best ? 1100.0 - 0.125 * i : 0.0;
      sink.on_progress(e);
    }
  }
  void finish(double at_s, std::int64_t evaluations, double total) {
    now_s = 50.0 + at_s;
    ResultEvent r;
    r.evaluations = evaluations;
    r.feasible = true;
    r.total_energy = total;
    sink.on_result(r);
  }
};

TerminalProgressOptions log_options() {
  TerminalProgressOptions o;
  o.after_s = 1.0;
  o.interval_s = 5.0;
  o.has_bound = true;
  o.bound_total_energy = 1000.0;
  return o;
}

TEST(TerminalProgress, LogGetsALineEveryIntervalOnceTheRunIsLong) {
  FakeRun run(log_options());
  run.evaluations(1, 160);  // 0.125 .. 20 s
  run.finish(20.5, 160, 1080.0);
  // Lines at 1 s (evaluation 8: J = 1099, 99 J/kg = 9.9 % over 1000), then every 5 s: 6 s
  // (48: 1094), 11 s (88: 1089), 16 s (128: 1084), and the final numbers.
  EXPECT_EQ(run.out.str(),
            "ttsep optimize: 8 evaluations, best J = 1099.000000 J/kg (+99.000000 J/kg, +9.9000 % over the trains alone), 1.0 s\n"
            "ttsep optimize: 48 evaluations, best J = 1094.000000 J/kg (+94.000000 J/kg, +9.4000 % over the trains alone), 6.0 s\n"
            "ttsep optimize: 88 evaluations, best J = 1089.000000 J/kg (+89.000000 J/kg, +8.9000 % over the trains alone), 11.0 s\n"
            "ttsep optimize: 128 evaluations, best J = 1084.000000 J/kg (+84.000000 J/kg, +8.4000 % over the trains alone), 16.0 s\n"
            "ttsep optimize: 160 evaluations, best J = 1080.000000 J/kg (+80.000000 J/kg, +8.0000 % over the trains alone), 20.5 s, done\n");
  EXPECT_EQ(run.sink.updates(), 5);
}

TEST(TerminalProgress, TerminalRedrawsOneLineAtMostAtTheRefreshRate) {
  TerminalProgressOptions o = log_options();
  o.tty = true;
  o.refresh_s = 0.5;
  o.has_bound = false;
  FakeRun run(o);
  run.evaluations(1, 32);  // 0.125 .. 4 s: redraws at 1, 1.5, ..., 4 s
  EXPECT_EQ(run.sink.updates(), 7);
  const std::string live = run.out.str();
  EXPECT_EQ(live.find('\n'), std::string::npos) << live;
  EXPECT_EQ(std::count(live.begin(), live.end(), '\r'), 7);
  EXPECT_EQ(live.substr(0, 46), "\rttsep optimize: 8 evaluations, best J = 1099.");
  EXPECT_EQ(live.substr(live.size() - 3), "\033[K");
  run.finish(4.375, 32, 1096.0);  // the line is ended, so the next output starts on its own
  EXPECT_EQ(run.out.str().substr(live.size()),
            "\rttsep optimize: 32 evaluations, best J = 1096.000000 J/kg, 4.4 s, done\033[K\n");
}

TEST(TerminalProgress, ShortRunsPrintNothingAndNoPointYetIsSaid) {
  FakeRun quick(log_options());
  quick.evaluations(1, 7);  // under 1 s
  quick.finish(0.9, 7, 1099.125);
  EXPECT_EQ(quick.out.str(), "");

  TerminalProgressOptions o = log_options();
  o.after_s = 0.0;
  FakeRun early(o);
  early.evaluations(1, 1);
  EXPECT_EQ(early.out.str(), "ttsep optimize: 1 evaluations, no feasible point yet, 0.1 s\n");
}

TEST(TerminalProgress, OptionsAreValidated) {
  TerminalProgressOptions o;
  EXPECT_EQ(o.validate(), "");
  o.after_s = -1.0;
  EXPECT_EQ(o.validate(), "after_s = -1: must be finite and >= 0");
  o = {};
  o.interval_s = 0.0;
  EXPECT_EQ(o.validate(), "interval_s = 0: must be finite and > 0");
}

// Several starts on several threads call the sink at once: every line stays whole, and the
// fan-out gives each sink every event.
TEST(TerminalProgress, MultiStartThreadsWriteWholeLinesThroughAFanOut) {
  TerminalProgressOptions o;
  o.after_s = 0.0;
  o.interval_s = 1e-9;  // (nearly) every evaluation
  std::ostringstream out;
  TerminalProgressSink terminal(o, out);
  RecordingProgressSink recording;
  FanOutProgressSink both;
  both.add(&terminal);
  both.add(&recording);
  both.add(nullptr);  // ignored
  OuterSearchOptions so;
  so.strategy = "cobyla";
  so.starts = 4;
  so.threads = 3;
  const SearchSummary r = run_outer_search(seed_problem(), so, &both);
  ASSERT_TRUE(usable(r.status));
  EXPECT_EQ(static_cast<std::int64_t>(recording.progress().size()), r.evaluations);
  EXPECT_EQ(recording.results().size(), 1u);
  std::istringstream lines(out.str());
  const std::regex whole(R"(ttsep optimize: [0-9]+ evaluations, (no feasible point yet|best J = [0-9]+\.[0-9]{6} J/kg), [0-9]+\.[0-9] s(, done)?)");
  std::string line, last;
  std::int64_t count = 0;
  while (std::getline(lines, line)) {
    EXPECT_TRUE(std::regex_match(line, whole)) << line;
    ++count;
    last = line;
  }
  EXPECT_EQ(count, terminal.updates());
  EXPECT_GT(count, r.evaluations / 2);
  char expected[96];
  std::snprintf(expected, sizeof expected, "ttsep optimize: %lld evaluations, best J = %.6f J/kg",
                static_cast<long long>(r.evaluations), r.best.total_energy);
  EXPECT_EQ(last.substr(0, std::string(expected).size()), expected);
  EXPECT_EQ(last.substr(last.size() - 6), ", done");
}

TEST(OuterSearch, MaxEvalsIsALimitWithAUsablePoint) {
  const SearchSummary r = search(seed_problem(), "cobyla", 8);
  EXPECT_EQ(r.status, SearchStatus::kLimitReached) << r.short_report();
  EXPECT_LE(r.evaluations, 8);
  EXPECT_TRUE(r.best.feasible);
}

// The coordinate search (no NLopt, coordinate_search.cpp) reaches the seed's optimum as found
// by the gradient method to 1e-8 relative in J (the documented tolerance of every local
// strategy), with a passing certificate.
TEST(CoordinateSearch, FindsTheSeedOptimum) {
  const SearchSummary ref = search(seed_problem(), "lbfgs");
  ASSERT_EQ(ref.status, SearchStatus::kConverged) << ref.short_report();
  const SearchSummary r = search(seed_problem(), "coordinate");
  ASSERT_EQ(r.status, SearchStatus::kConverged) << r.short_report();
  EXPECT_EQ(find_algorithm("coordinate")->backend, Backend::kCoordinate);
  EXPECT_CLOSE(r.best.total_energy, ref.best.total_energy, 1e-8);
  EXPECT_GE(r.best.total_energy, ref.best.total_energy * (1.0 - 1e-10));
  EXPECT_TRUE(r.certificate.probe_ok) << r.short_report();
  EXPECT_LT(r.certificate.kkt_residual_rel, 1e-4) << r.short_report();
  ASSERT_EQ(r.s.size(), 6u);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(r.s[static_cast<std::size_t>(i) + 2], ref.s[static_cast<std::size_t>(i) + 2], 1.0);
  EXPECT_EQ(r.starts.front().nlopt_result, "xtol_reached");
}

// From every start (the default and random ones) the result is the best point evaluated and
// never worse than the start; every point evaluated is inside the bounds and ordered.
TEST(CoordinateSearch, NeverWorseThanItsStartAndStaysFeasible) {
  const SeparationProblem& p = seed_problem();
  OuterSearchOptions o;
  o.strategy = "coordinate";
  o.starts = 4;
  o.threads = 1;
  RecordingProgressSink sink;
  const SearchSummary r = run_outer_search(p, o, &sink);
  ASSERT_TRUE(usable(r.status)) << r.short_report();
  const std::vector<ProgressEvent> events = sink.progress();
  ASSERT_EQ(static_cast<std::int64_t>(events.size()), r.evaluations);
  for (const ProgressEvent& e : events) {
    const std::vector<double> x = p.free_times(e.s);
    EXPECT_LE(p.bound_violation_s(x), 0.0) << "evaluation " << e.evaluation;
    EXPECT_LT(x[0], x[1]) << "evaluation " << e.evaluation;
  }
  for (const StartResult& s : r.starts) {
    const SeparationEvaluation start = p.evaluate(s.x0);
    ASSERT_TRUE(start.feasible) << "start " << s.start_index;
    ASSERT_TRUE(s.feasible) << "start " << s.start_index;
    EXPECT_LE(s.total_energy, start.total_energy) << "start " << s.start_index;
    // The reported energy is the lowest feasible one among this start's evaluations.
    double lowest = start.total_energy;
    for (const ProgressEvent& e : events) {
      if (e.start_index == s.start_index && e.feasible) lowest = std::min(lowest, e.total_energy);
    }
    EXPECT_EQ(s.total_energy, lowest) << "start " << s.start_index;
  }
}

TEST(CoordinateSearch, MaxEvalsIsAHardLimit) {
  for (int limit : {1, 2, 7, 30}) {
    RecordingProgressSink sink;
    const SearchSummary r = search(seed_problem(), "coordinate", limit, &sink);
    EXPECT_EQ(r.status, SearchStatus::kLimitReached) << limit << ": " << r.short_report();
    EXPECT_EQ(r.evaluations, limit);
    EXPECT_EQ(static_cast<std::int64_t>(sink.progress().size()), r.evaluations);
    EXPECT_TRUE(r.best.feasible);
    EXPECT_EQ(r.starts.front().nlopt_result, "maxeval_reached");
  }
}

// Random lines (fixed seed): the certificate holds and cobyla agrees with the gradient method.
TEST(OuterSearch, RandomScenariosAreCertified) {
  std::mt19937_64 rng(7);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  int solved = 0;
  for (int trial = 0; trial < 4; ++trial) {
    TwoTrainLine line = seed_line();
    line.reference_times_s.reset();
    const int n = 3 + trial % 3;
    line.track.signals_m = {0.0};
    for (int j = 0; j < n; ++j) line.track.signals_m.push_back(line.track.signals_m.back() + uniform(2e3, 6e3));
    const SeparationProblem probe(line);
    const double fastest = probe.leader_fastest().journey_time_s();
    line.leader_journey_s = fastest * uniform(1.2, 1.5);
    line.follower_journey_s = fastest * uniform(1.2, 1.5);
    line.follower_depart_s = line.leader_journey_s * uniform(0.25, 0.4);
    const SeparationProblem p(line);
    if (!p.feasibility().ok) continue;
    const SearchSummary a = search(p, "cobyla");
    const SearchSummary b = search(p, "lbfgs");
    ASSERT_TRUE(usable(a.status)) << "trial " << trial << ": " << a.short_report();
    ASSERT_TRUE(usable(b.status)) << "trial " << trial << ": " << b.short_report();
    EXPECT_CLOSE(a.best.total_energy, b.best.total_energy, 1e-8) << "trial " << trial;
    for (const SearchSummary* r : {&a, &b}) {
      EXPECT_TRUE(r->certificate.probe_ok) << "trial " << trial << ": " << r->short_report();
      EXPECT_LT(r->certificate.kkt_residual_rel, 1e-4) << "trial " << trial << ": " << r->short_report();
    }
    ++solved;
  }
  EXPECT_GE(solved, 2);
}

}  // namespace

// Twelve short sections and a tight headway: the optimum sits where the follower's window
// at x_10 becomes active with a multiplier that jumps (J has a kink in s_11). The
// certificate must recognise it from one-sided steps instead of reporting a large KKT
// residual, and a finer independent probe must confirm both sides are higher.
TEST(OuterSearch, KinkAtTheOptimumIsCertifiedByOneSidedSlopes) {
  const app::Scenario sc = app::parse_scenario(R"toml(
name = "short"
[track]
signals = [0.0, 1475.9, 3564.4, 5304.3, 7512.1, 9763.6, 10894.6, 11921.0, 14595.9, 16114.6, 17583.3, 20574.6, 22515.1]
[leader]
power = 0.8
brake = 0.6
resistance = [0.01, 0.00012, 1.6e-05]
journey_time = 1500
[follower]
power = 0.8
brake = 0.6
resistance = [0.01, 0.00012, 1.6e-05]
depart = 180
journey_time = 1500
)toml", "short-sections");
  const SeparationProblem problem(app::line_of(sc));
  const SearchSummary r = search(problem, "cobyla");
  ASSERT_EQ(r.status, SearchStatus::kConverged) << r.short_report();
  EXPECT_TRUE(r.certificate.probe_ok);
  ASSERT_FALSE(r.certificate.kinks.empty()) << r.certificate.short_report();
  EXPECT_LT(r.certificate.kkt_residual_rel, 1e-4) << r.certificate.short_report();
  for (int j : r.certificate.kinks) {
    const std::size_t i = static_cast<std::size_t>(j - 2);
    EXPECT_GT(std::abs(r.best.gradient[i]), 1e-3);  // the reported slope is one-sided
    for (double h : {-0.01, 0.01}) {
      std::vector<double> y = problem.free_times(r.s);
      y[i] += h;
      const SeparationEvaluation e = problem.evaluate(y);
      if (e.feasible) {
        EXPECT_GE(e.total_energy, r.best.total_energy - 1e-9) << j << " " << h;
      }
    }
  }
}

// A long line (64 sections of 1.5-3 km, a freight leader and a faster follower): whatever
// the strategy does with its first evaluations (BOBYQA moves its initial point), the
// result is never worse than the start, and the evaluation limit holds.
TEST(OuterSearch, NeverWorseThanTheStartOnALongLine) {
  std::mt19937_64 rng(64);
  std::uniform_real_distribution<double> len(1500.0, 3000.0);
  std::string signals = "0.0";
  double x = 0.0;
  for (int j = 0; j < 64; ++j) signals += ", " + std::to_string(x += len(rng));
  const app::Scenario sc = app::parse_scenario(R"(name = "line64"
[track]
signals = [)" + signals + R"(]
[leader]
power = 0.8
brake = 0.4
resistance = [0.01, 1.0e-4, 3.0e-5]
journey_time = 7000.0
[follower]
power = 1.5
brake = 0.5
resistance = [0.008, 1.0e-4, 2.0e-5]
depart = 300.0
journey_time = 6900.0
)", "line64");
  const SeparationProblem problem(app::line_of(sc));
  const SeparationEvaluation start = problem.evaluate(problem.default_start());
  ASSERT_TRUE(problem.feasibility().ok) << problem.feasibility().message;
  ASSERT_TRUE(start.feasible) << start.message;
  for (const char* name : {"bobyqa", "cobyla", "sbplx", "coordinate"}) {
    const SearchSummary r = search(problem, name, 20);
    ASSERT_TRUE(r.best.feasible) << name << ": " << r.short_report();
    EXPECT_LE(r.best.total_energy, start.total_energy) << name;
    EXPECT_LE(r.evaluations, 20) << name;
  }
}

// ---- random two-train scenarios ----------------------------------------------------------

namespace {

using namespace ttsep;
using namespace ttsep::outer;

// Scenarios of the kinds planners run and the seed does not cover: short sections (0.4-2 km),
// tight timetables (0.5-5 % above the fastest runs, headway a little above the tightest
// feasible one), mixed fleets (a freight train with r1 > 0 behind or ahead of a passenger
// train) and longer lines (15-30 sections). The follower is the tighter train, so the
// separation binds.
struct RandomLine {
  TwoTrainLine line;
  std::string kind;
};

Train random_passenger(std::mt19937_64& rng) {
  return ttsep::testing::random_train(rng, {1.0, 3.0, 0.3, 0.5, 3e-3, 8e-3, 1e-5, 2e-4, 1e-5, 8e-5, 0.5, 0.0});
}

Train random_freight(std::mt19937_64& rng) {
  return ttsep::testing::random_train(rng, {0.4, 0.8, 0.15, 0.2, 5e-3, 8e-3, 5e-5, 3e-4, 2e-5, 1e-4});
}

RandomLine random_line(std::mt19937_64& rng, int index) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  static const char* kKinds[] = {"short sections", "tight", "mixed fleet", "long line"};
  RandomLine r;
  const int kind = index % 4;
  r.kind = kKinds[kind];
  TwoTrainLine& L = r.line;
  const int n = kind == 3 ? 15 + static_cast<int>(u(rng) * 16) : 3 + static_cast<int>(u(rng) * 10);
  L.track.signals_m = {0.0};
  for (int j = 0; j < n; ++j) {
    double len = kind == 0 ? 400.0 + 1600.0 * u(rng) : 1500.0 + 1500.0 * u(rng);
    if (kind == 1 && u(rng) < 0.3) len = 3000.0 + 20000.0 * u(rng);
    L.track.signals_m.push_back(L.track.signals_m.back() + len);
  }
  L.leader = random_passenger(rng);
  L.follower = kind == 2 ? random_freight(rng) : random_passenger(rng);
  if (kind == 2 && u(rng) < 0.5) std::swap(L.leader, L.follower);
  const double f1 = fastest_run(PhaseIntegrals(L.leader), L.track).journey_time_s();
  const double f2 = fastest_run(PhaseIntegrals(L.follower), L.track).journey_time_s();
  L.leader_journey_s = f1 * (kind == 1 ? 1.01 + 0.08 * u(rng) : 1.05 + 0.5 * u(rng));
  L.follower_journey_s = f2 * (kind == 1 ? 1.005 + 0.05 * u(rng) : 1.02 + 0.2 * u(rng));
  // Headway: a little above the tightest one with any feasible timetable (bisection).
  auto feasible = [&](double h) {
    TwoTrainLine M = L;
    M.follower_depart_s = h;
    return SeparationProblem(M).feasibility().ok;
  };
  double lo = 0.0, hi = 0.999 * L.leader_journey_s;
  if (!feasible(hi)) return r;  // caller skips it
  for (int k = 0; k < 40; ++k) (feasible(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  L.follower_depart_s = hi * (1.0 + (kind == 1 ? 0.02 : 0.3) * u(rng)) + 1.0;
  return r;
}

// slsqp (exact gradients) must converge with a certificate, and a derivative-free search
// from the same start (cobyla) must not find anything cheaper: the optimum is checked by an
// algorithm that never sees the sensitivities. Line 13 (tight, 12 sections) has its optimum
// on a kink of J (the leader's first block changes from power-coast to power-hold-coast
// there; IPOPT's transcription converges to the same energy): slsqp stops next to it and
// only the derivative-free polish certifies it.
TEST(RandomLines, SearchConvergesWithACertificateAndNoStrategyBeatsIt) {
  std::mt19937_64 rng(4242);
  int checked = 0;
  for (int i = 0; i < 24; ++i) {
    const RandomLine r = random_line(rng, i);
    SCOPED_TRACE("line " + std::to_string(i) + " (" + r.kind + ", " +
                 std::to_string(r.line.n_sections()) + " sections)");
    const SeparationProblem p(r.line);
    if (!p.feasibility().ok) continue;
    OuterSearchOptions o;
    o.strategy = "slsqp";
    o.threads = 1;
    const SearchSummary s = run_outer_search(p, o);
    ASSERT_TRUE(usable(s.status)) << s.message;
    EXPECT_TRUE(s.certificate.probe_ok) << s.short_report();
    EXPECT_LE(s.certificate.kkt_residual_rel, 1e-6) << s.short_report();
    o.strategy = "cobyla";
    o.max_evals = 4000;
    const SearchSummary c = run_outer_search(p, o);
    ASSERT_TRUE(usable(c.status)) << c.message;
    EXPECT_GE(c.best.total_energy, s.best.total_energy * (1.0 - 1e-8)) << c.short_report();
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

}  // namespace

namespace {

// With a headway so long that the trains never meet, J is at its floor (both trains alone)
// at the default start: the search stops there after one evaluation, whatever the strategy.
TEST(OuterSearch, SeparationThatCostsNothingStopsAtTheFloor) {
  ttsep::outer::TwoTrainLine line = ttsep::app::line_of(ttsep::app::default_scenario());
  line.follower_depart_s = 3600.0;
  const ttsep::outer::SeparationProblem p(line);
  ASSERT_TRUE(p.feasibility().ok) << p.feasibility().message;
  const double floor = p.leader_alone().energy + p.follower_alone().energy;
  for (const char* name : {"cobyla", "sbplx", "slsqp"}) {
    ttsep::outer::OuterSearchOptions o;
    o.strategy = name;
    const auto s = ttsep::outer::run_outer_search(p, o);
    ASSERT_EQ(s.status, ttsep::outer::SearchStatus::kConverged) << name << ": " << s.message;
    EXPECT_EQ(s.evaluations, 1) << name;
    EXPECT_CLOSE(s.best.total_energy, floor, 1e-12) << name;
    EXPECT_TRUE(s.certificate.probe_ok) << name;
    EXPECT_TRUE(s.certificate.at_floor) << name;
  }
  // And it is the floor: the follower's times are not even constrained there.
  const auto e = p.evaluate(p.default_start());
  EXPECT_TRUE(e.follower.active.empty());
  // Where the separation binds, the certificate probes as before.
  const auto seed = ttsep::outer::run_outer_search(seed_problem(), {});
  EXPECT_FALSE(seed.certificate.at_floor);
  EXPECT_GT(seed.certificate.probes, 0);
}

}  // namespace

// ---- guided derivative-free search (cobyla, sbplx): certified stop, active subset ----------

namespace {

const SeparationProblem& bench_problem(const std::string& name) {
  static std::map<std::string, SeparationProblem> problems;
  auto it = problems.find(name);
  if (it == problems.end()) {
    const app::Scenario sc = app::load_scenario(std::string(TTSEP_BENCH_SCENARIOS) + "/" + name + ".toml");
    it = problems.emplace(name, SeparationProblem(app::line_of(sc))).first;
  }
  return it->second;
}

// On a 64-section line (62 free times) cobyla and sbplx used to run 1900-2000 evaluations
// (sbplx to its limit) for what lbfgs finds in 8: they stop by themselves now, at lbfgs's
// optimum, having moved only the free times J depends on.
TEST(GuidedSearch, CobylaAndSbplxConvergeByThemselvesOnA64SectionLine) {
  const SeparationProblem& p = bench_problem("line64-tight");
  const SearchSummary ref = search(p, "lbfgs");
  ASSERT_EQ(ref.status, SearchStatus::kConverged) << ref.short_report();
  ASSERT_TRUE(ref.certificate.probe_ok) << ref.short_report();
  for (const char* name : {"cobyla", "sbplx"}) {
    const SearchSummary r = search(p, name);
    ASSERT_EQ(r.status, SearchStatus::kConverged) << name << ": " << r.short_report();
    ASSERT_EQ(r.starts.size(), 1u);
    const StartResult& s = r.starts[0];
    EXPECT_NE(s.nlopt_result, "maxeval_reached") << name;
    EXPECT_NE(s.nlopt_result, "maxtime_reached") << name;
    EXPECT_CLOSE(r.best.total_energy, ref.best.total_energy, 1e-9) << name;
    EXPECT_LE(r.evaluations + s.check_evaluations, 400) << name << ": " << r.short_report();
    EXPECT_LT(s.moved_free_times, p.n_free()) << name;
    EXPECT_TRUE(r.certificate.probe_ok) << name << ": " << r.short_report();
  }
}

// Where the default start is already optimal (every sensitivity 0, the probe passes), the
// certificate stops the search after the start's evaluations; the final certificate is
// still computed, and agrees. The old cobyla ran to its 60 s limit on this line.
TEST(GuidedSearch, CertificateStopsAnOptimalStartOnA256SectionLine) {
  const SeparationProblem& p = bench_problem("line256-tight");
  const SearchSummary ref = search(p, "lbfgs");
  ASSERT_EQ(ref.status, SearchStatus::kConverged) << ref.short_report();
  for (const char* name : {"cobyla", "sbplx"}) {
    const SearchSummary r = search(p, name);
    ASSERT_EQ(r.status, SearchStatus::kConverged) << name << ": " << r.short_report();
    const StartResult& s = r.starts[0];
    EXPECT_EQ(s.nlopt_result, "certified") << name << ": " << r.short_report();
    EXPECT_NE(r.message.find("stopped by the certificate"), std::string::npos) << r.message;
    EXPECT_LE(r.evaluations, 3) << name;
    EXPECT_GT(s.check_evaluations, 0) << name;
    EXPECT_CLOSE(r.best.total_energy, ref.best.total_energy, 1e-12) << name;
    EXPECT_TRUE(r.certificate.computed);
    EXPECT_GT(r.certificate.probes, 0) << name;
    EXPECT_TRUE(r.certificate.probe_ok) << name;
    EXPECT_LE(r.certificate.kkt_residual_rel, 1e-6) << name;
  }
}

// The certificate that stopped a guided search is reused as the result's: it must be exactly
// what certify() computes again at the result.
TEST(GuidedSearch, StopCertificateIsTheResultsCertificate) {
  const SeparationProblem& p = bench_problem("line16-tight");
  const SearchSummary r = search(p, "cobyla");
  ASSERT_EQ(r.starts[0].nlopt_result, "certified") << r.short_report();
  ASSERT_TRUE(r.starts[0].certificate.computed);
  const Certificate again = certify(p, r.best);
  EXPECT_TRUE(again.probe_ok);
  EXPECT_EQ(r.certificate.kkt_residual, again.kkt_residual);
  EXPECT_EQ(r.certificate.kkt_residual_rel, again.kkt_residual_rel);
  EXPECT_EQ(r.certificate.probes, again.probes);
  EXPECT_EQ(r.certificate.probe_worst_change, again.probe_worst_change);
  EXPECT_EQ(r.certificate.kinks, again.kinks);
  EXPECT_EQ(r.certificate.kkt_components, again.kkt_components);
}

// Where NLopt's own stop is at a point whose certificate nearly holds (probe passed, KKT
// residual <= refocus_kkt_rel), no focus round runs: the seed's line with the follower leaving
// at 2700 s (the headway-sweep campaign's point) stops by xtol at KKT ~4e-6, and focus rounds
// there (refocus_kkt_rel = 0) spend evaluations without lowering J by 1e-12 relative.
TEST(GuidedSearch, NoFocusRoundWhereTheStopsCertificateNearlyHolds) {
  TwoTrainLine line = seed_line();
  line.follower_depart_s = 2700.0;
  line.reference_times_s.reset();
  const SeparationProblem p(line);
  OuterSearchOptions o;
  o.strategy = "cobyla";
  o.max_evals = 300;
  const SearchSummary gated = run_outer_search(p, o);
  ASSERT_EQ(gated.status, SearchStatus::kConverged) << gated.short_report();
  EXPECT_EQ(gated.starts[0].focus_rounds, 0);
  EXPECT_TRUE(gated.certificate.probe_ok);
  EXPECT_LE(gated.certificate.kkt_residual_rel, o.refocus_kkt_rel);
  o.refocus_kkt_rel = 0.0;
  const SearchSummary rounds = run_outer_search(p, o);
  ASSERT_EQ(rounds.status, SearchStatus::kConverged) << rounds.short_report();
  EXPECT_GE(rounds.starts[0].focus_rounds, 1);
  EXPECT_GT(rounds.evaluations, gated.evaluations);
  EXPECT_GE(rounds.best.total_energy, gated.best.total_energy * (1.0 - 1e-12));
  o = {};
  o.refocus_kkt_rel = -1.0;
  EXPECT_NE(o.validate().find("refocus_kkt_rel = -1"), std::string::npos) << o.validate();
}

// The guide can be switched off: then cobyla is NLopt's alone (all free times, its own stop).
TEST(GuidedSearch, OffMeansPlainNlopt) {
  const SeparationProblem& p = bench_problem("line16-tight");
  OuterSearchOptions o;
  o.strategy = "cobyla";
  o.max_evals = 60;
  const SearchSummary on = run_outer_search(p, o);
  EXPECT_EQ(on.starts[0].nlopt_result, "certified") << on.short_report();
  o.certified_stop_kkt_rel = 0.0;
  o.active_subset = false;
  const SearchSummary off = run_outer_search(p, o);
  EXPECT_EQ(off.status, SearchStatus::kLimitReached) << off.short_report();
  EXPECT_EQ(off.starts[0].moved_free_times, p.n_free());
  EXPECT_EQ(off.starts[0].check_evaluations, 0);
  EXPECT_EQ(off.evaluations, 60);
  EXPECT_GE(off.best.total_energy, on.best.total_energy * (1.0 - 1e-12));
  o = {};
  o.certified_stop_kkt_rel = -1.0;
  EXPECT_NE(o.validate().find("certified_stop_kkt_rel = -1"), std::string::npos) << o.validate();
}

// From the default start cobyla and sbplx move only the free times with a sensitivity or an
// active window, enlarged on demand; on random lines they reach what slsqp finds (a kink
// optimum, line 13, only to cobyla's own tolerance: there they stop by xtol, not by the
// certificate, whose 1 ms kink steps would accept a point that close to it).
TEST(GuidedSearch, SubsetSearchReachesTheOptimumOnRandomLines) {
  std::mt19937_64 rng(4242);
  int checked = 0, certified = 0;
  for (int i = 0; i < 24; ++i) {
    const RandomLine r = random_line(rng, i);
    SCOPED_TRACE("line " + std::to_string(i) + " (" + r.kind + ")");
    const SeparationProblem p(r.line);
    if (!p.feasibility().ok) continue;
    OuterSearchOptions o;
    o.strategy = "slsqp";
    const SearchSummary ref = run_outer_search(p, o);
    ASSERT_TRUE(usable(ref.status)) << ref.message;
    for (const char* name : {"cobyla", "sbplx"}) {
      o.strategy = name;
      const SearchSummary g = run_outer_search(p, o);
      ASSERT_EQ(g.status, SearchStatus::kConverged) << name << ": " << g.short_report();
      EXPECT_CLOSE(g.best.total_energy, ref.best.total_energy, i == 13 ? 5e-9 : 1e-9) << name;
      EXPECT_LE(g.starts[0].moved_free_times, p.n_free());
      certified += g.starts[0].nlopt_result == "certified";
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
  EXPECT_GE(certified, 8);
}

}  // namespace

namespace {
const char* kStallLine = R"toml(
[track]
signals = [0.0, 2000.0, 4000.0, 6000.0]
gradient = [[0, 0], [3000, 40]]
[leader]
power = 3.0
brake = 0.3
resistance = [6.75e-3, 0.0, 5e-5]
max_force = 0.3
journey_time = 900.0
[follower]
power = 3.0
brake = 0.3
resistance = [6.75e-3, 0.0, 5e-5]
depart = 300.0
journey_time = 900.0
)toml";
}  // namespace

// A train that cannot drive the line (here the leader's force limit, 0.3 m/s^2, is below the
// 40 per mille climb's 0.39 m/s^2): the fastest run has no times, and the problem says which
// train and why instead of comparing NaN bounds; the search makes no evaluation.
TEST(OuterSearchRealLine, UndrivableLineNamesTheTrainAndTheReason) {
  const app::Scenario sc = app::parse_scenario(kStallLine, "stall");  // read without error
  ASSERT_FALSE(fastest_run(PhaseIntegrals(sc.leader), sc.track).ok());
  const SeparationProblem p(app::line_of(sc));
  EXPECT_FALSE(p.feasibility().ok);
  EXPECT_NE(p.feasibility().message.find("leader: cannot drive the line: the train stalls"), std::string::npos)
      << p.feasibility().message;
  OuterSearchOptions o;
  const SearchSummary r = run_outer_search(p, o);
  EXPECT_EQ(r.status, SearchStatus::kInfeasible);
  EXPECT_EQ(r.evaluations, 0);
  EXPECT_EQ(r.message, p.feasibility().message);
}

// An inner problem the exact solver refuses (kInvalidInput) is not an infeasible point: the
// search stops and reports the inner message. Here TTOBench's reference line with its 100 km/h
// zone, the VIRM6 leading at 1.2 x its fastest run and the KISS 120 s behind at 1.25 x (the layout
// of results/bench/real-lines-optimize.md): at the start the follower's earliest time at x_12 binds
// on graded track and its run then needs a shape at the zone's limit the exact solver refuses
// (before this, cobyla spent all 200 evaluations and ended `failed: stopped at max_evals`). (The
// scenarios first used here, the follower catching up on +5 per mille and then the FLIRT behind
// the VIRM6 on the 120 km/h line, are solved since the final block without a hold and the limits
// in a pinned block are.)
TEST(OuterSearchRealLine, RefusedInnerProblemStopsTheSearchWithItsMessage) {
  app::ImportArgs args;
  const std::string data = std::string(TTSEP_SOURCE_DIR) + "/data/ttobench/";
  args.track_path = data + "tracks/00_var_speed_limit_100.json";
  args.train_path = data + "trains/NL_Intercity_VIRM6.json";
  args.follower_train_path = data + "trains/CH_Stadler_KISS_SBB.json";
  args.signals = "2000,4000,6000,8000,10000,12000,14000,16000,18000,20000,22000,24000,"
                 "30000,32000,34000,36000,38000,40000,42000,44000,46000,48000";
  args.journey_factor = 1.2;
  args.follower_journey_factor = 1.25;
  args.follower_depart_s = 120.0;
  const app::Scenario sc = app::parse_scenario(app::import_ttobench(args), "speed-limit-100");
  const SeparationProblem p(app::line_of(sc));
  ASSERT_TRUE(p.feasibility().ok) << p.feasibility().message;
  ASSERT_TRUE(p.alone_ok());
  const SeparationEvaluation start = p.evaluate(p.default_start(1e-3));
  if (start.unsupported.empty()) {
    GTEST_SKIP() << "the start is no longer refused (" << (start.feasible ? "feasible" : start.message)
                 << "): binding windows on graded track are solved; choose another refused input";
  }
  EXPECT_FALSE(start.feasible);
  EXPECT_NE(start.unsupported.find("track.speed_limit: the limit of"), std::string::npos) << start.unsupported;
  for (const char* strategy : {"cobyla", "coordinate"}) {
    SCOPED_TRACE(strategy);
    OuterSearchOptions o;
    o.strategy = strategy;
    o.max_evals = 200;
    const SearchSummary r = run_outer_search(p, o);
    EXPECT_EQ(r.status, SearchStatus::kInvalidInput) << r.message;
    EXPECT_NE(r.message.find(start.unsupported), std::string::npos) << r.message;
    EXPECT_LT(r.evaluations, 20);
  }
}

namespace {

// Graded track: an evaluation warm-started from a nearby one (the search's trial points, the
// certificate's probes) reuses each train's run alone and begins each pinned round's Newton
// method at the earlier hold speeds and Jacobian. The answer is the cold one's: the same
// active windows, energies and sensitivities to the Newton tolerance. TTOBench's +5 per mille
// line with the VIRM6 leading and the FLIRT following 120 s behind (results/bench/
// real-lines-optimize.md): the leader's latest time at x_13 and the follower's earliest at x_12
// bind; moves of s_13 (the pinned time itself), of s_10 (a window that does not bind) and of
// both, from 1 ms to 20 s.
TEST(OuterSearchRealLine, WarmStartedEvaluationsGiveTheColdAnswer) {
  app::ImportArgs args;
  const std::string data = std::string(TTSEP_SOURCE_DIR) + "/data/ttobench/";
  args.track_path = data + "tracks/00_var_gradient_plus_5.json";
  args.train_path = data + "trains/NL_Intercity_VIRM6.json";
  args.follower_train_path = data + "trains/CH_Stadler_FLIRT_TPF.json";
  args.signals = "2000,4000,6000,8000,10000,12000,14000,16000,18000,20000,22000,24000,"
                 "30000,32000,34000,36000,38000,40000,42000,44000,46000,48000";
  args.journey_factor = 1.2;
  args.follower_journey_factor = 1.25;
  args.follower_depart_s = 120.0;
  const app::Scenario sc = app::parse_scenario(app::import_ttobench(args), "plus5-virm6-flirt-120");
  const SeparationProblem p(app::line_of(sc));
  ASSERT_TRUE(p.feasibility().ok) << p.feasibility().message;
  // Near the optimum (slsqp's, rounded to 1 ms).
  const std::vector<double> x0 = p.free_times(app::parse_times_list(
      "0,120,169.111,229.289,289.466,349.644,409.821,469.998,530.176,590.353,650.531,710.708,770.885,915.658,"
      "1011.595,1071.772,1131.950,1192.127,1252.759,1318.672,1392.202,1475.084,1569.866,1611.5378716494183,"
      "1723.5443296117433"));
  const SeparationEvaluation base = p.evaluate(x0);
  ASSERT_TRUE(base.feasible) << base.message;
  ASSERT_EQ(base.leader.active, std::vector<int>{13});
  ASSERT_EQ(base.follower.active, std::vector<int>{12});
  for (const auto& [i13, i10] : std::vector<std::pair<double, double>>{{1e-3, 0}, {0.5, 0}, {-0.5, 0}, {5, 0}, {-20, 0},
                                                                        {0, 0.5}, {0, -3}, {0.5, 0.5}, {-2, 3}}) {
    std::vector<double> x = x0;
    x[11] += i13;
    x[8] += i10;
    SCOPED_TRACE("s_13 + " + std::to_string(i13) + ", s_10 + " + std::to_string(i10));
    const SeparationEvaluation cold = p.evaluate(x);
    const SeparationEvaluation warm = p.evaluate_near(x, base);
    ASSERT_TRUE(cold.feasible) << cold.message;
    ASSERT_TRUE(warm.feasible) << warm.message;
    EXPECT_EQ(warm.leader.active, cold.leader.active);
    EXPECT_EQ(warm.follower.active, cold.follower.active);
    // Both end Newton's method at the times' round-off (a few steps past its tolerance).
    EXPECT_CLOSE(warm.total_energy, cold.total_energy, 1e-13);
    for (std::size_t k = 0; k < x.size(); ++k) EXPECT_CLOSE(warm.gradient[k], cold.gradient[k], 1e-10, 1e-12) << k;
    // A cold evaluation starts from each train's run alone (WarmStart::cold): bit-identical
    // to a solve from nothing.
    const SingleTrainSolver solver;
    for (int i = 0; i < 2; ++i) {
      const Train& train = i == 0 ? sc.leader : sc.follower;
      const Strategy none = solver.solve(train, sc.track, p.timetable().windows(i, cold.s));
      const Strategy& from_alone = cold.trains[static_cast<std::size_t>(i)];
      EXPECT_EQ(from_alone.energy, none.energy) << i;
      EXPECT_EQ(from_alone.hold_speeds_mps, none.hold_speeds_mps) << i;
      EXPECT_EQ(from_alone.d_energy_d_latest, none.d_energy_d_latest) << i;
    }
  }
}

}  // namespace
