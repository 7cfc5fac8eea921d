// LCM progress publishing (outer/lcm_progress_sink.cpp): only memq:// and file:// URLs, never the
// default multicast URL. Messages written to a file:// log are read back with lcm::LogFile and
// decoded with the generated types (progress_v2_t, result_v2_t).

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "app/optimize_command.hpp"
#include "app/scenario.hpp"
#include "outer/fleet.hpp"
#include "outer/lcm_progress_sink.hpp"
#include "outer/outer_search.hpp"
#include "outer/separation_problem.hpp"
#include "ttsep/progress_v2_t.hpp"
#include "ttsep/result_v2_t.hpp"

namespace {

using namespace ttsep;
using namespace ttsep::outer;

const SeparationProblem& seed_problem() {
  static const SeparationProblem problem(app::line_of(app::default_scenario()));
  return problem;
}

std::string temp_log(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("ttsep_" + name + "_" + std::to_string(::getpid()) + ".lcmlog");
  std::filesystem::remove(p);
  return p.string();
}

struct Decoded {
  std::vector<ttsep::progress_v2_t> progress;
  std::vector<ttsep::result_v2_t> results;
  int undecodable = 0;
};

Decoded read_log(const std::string& path) {
  Decoded d;
  lcm::LogFile log(path, "r");
  EXPECT_TRUE(log.good()) << path;
  if (!log.good()) return d;
  for (const lcm::LogEvent* e = log.readNextEvent(); e; e = log.readNextEvent()) {
    if (e->channel == "TTSEP_PROGRESS") {
      ttsep::progress_v2_t m;
      if (m.decode(e->data, 0, e->datalen) == e->datalen) d.progress.push_back(m); else ++d.undecodable;
    } else if (e->channel == "TTSEP_RESULT") {
      ttsep::result_v2_t m;
      if (m.decode(e->data, 0, e->datalen) == e->datalen) d.results.push_back(m); else ++d.undecodable;
    } else {
      ++d.undecodable;
    }
  }
  return d;
}

TEST(OuterLcm, EveryEvaluationToAFileLogDecodes) {
  const std::string path = temp_log("every");
  SearchSummary r;
  LcmPublishStats stats;
  {
    LcmProgressOptions o;
    o.url = "file://" + path + "?mode=w";
    o.every_n = 1;
    o.scenario = "seed-example";
    LcmProgressSink sink(o);
    ASSERT_TRUE(sink.good());
    OuterSearchOptions so;
    so.strategy = "cobyla";
    so.run_id = "test-every";
    r = run_outer_search(seed_problem(), so, &sink);
    stats = sink.stats();
  }  // closes the log
  ASSERT_TRUE(usable(r.status)) << r.short_report();
  const Decoded d = read_log(path);
  EXPECT_EQ(d.undecodable, 0);
  ASSERT_EQ(static_cast<std::int64_t>(d.progress.size()), r.evaluations);
  EXPECT_EQ(stats.progress_published, r.evaluations);
  ASSERT_EQ(d.results.size(), 1u);
  for (std::size_t i = 0; i < d.progress.size(); ++i) {
    const ttsep::progress_v2_t& m = d.progress[i];
    EXPECT_EQ(m.evaluation, static_cast<std::int64_t>(i) + 1);
    EXPECT_EQ(m.run_id, "test-every");
    EXPECT_EQ(m.run_start, i == 0);
    EXPECT_EQ(m.run_start_utime, d.progress.front().run_start_utime);
    EXPECT_LE(m.run_start_utime, m.utime);
    EXPECT_EQ(m.scenario, "seed-example");  // LcmProgressOptions::scenario: the search sends none
    EXPECT_EQ(m.strategy, "cobyla");
    ASSERT_EQ(m.n_trains, 2);
    EXPECT_EQ(m.train_names, (std::vector<std::string>{"leader", "follower"}));
    ASSERT_EQ(m.n_pairs, 1);
    ASSERT_EQ(m.n_s, 6);
    EXPECT_EQ(m.s[0][0], 0.0);
    EXPECT_GT(m.utime, 0);
    if (m.feasible) {
      EXPECT_DOUBLE_EQ(m.total_energy, m.train_energy[0] + m.train_energy[1]);
    } else {
      EXPECT_TRUE(std::isnan(m.total_energy));
    }
    EXPECT_EQ(m.has_best, !std::isnan(m.best_total_energy));
  }
  const ttsep::result_v2_t& res = d.results.front();
  EXPECT_EQ(res.status, "converged");
  EXPECT_EQ(res.scenario, "seed-example");
  EXPECT_EQ(res.run_id, "test-every");
  EXPECT_EQ(res.run_start_utime, d.progress.front().run_start_utime);
  EXPECT_EQ(res.total_energy, r.best.total_energy);
  ASSERT_EQ(res.n_pairs, 1);
  EXPECT_EQ(res.s[0], r.s);
  EXPECT_EQ(res.evaluations, r.evaluations);
  EXPECT_EQ(res.kkt_residual, r.certificate.kkt_residual);
  EXPECT_TRUE(res.probe_ok);
  ASSERT_EQ(res.n_trains, 2);
  ASSERT_EQ(res.trains.size(), 2u);
  EXPECT_EQ(res.trains[0].name, "leader");
  EXPECT_EQ(res.trains[0].energy, r.best.leader_energy);
  EXPECT_EQ(res.trains[1].energy, r.best.follower_energy);
  EXPECT_GT(res.trains[0].n_points, 10);
  EXPECT_EQ(res.trains[0].x_m.size(), static_cast<std::size_t>(res.trains[0].n_points));
  EXPECT_EQ(res.trains[1].t_s.size(), static_cast<std::size_t>(res.trains[1].n_points));
  EXPECT_DOUBLE_EQ(res.trains[0].x_m.back(), 144000.0);
  EXPECT_DOUBLE_EQ(res.trains[1].t_s.back(), 8400.0);
  // The last progress message's best-so-far is the result.
  EXPECT_EQ(d.progress.back().best_total_energy, res.total_energy);
  std::filesystem::remove(path);
}

TEST(OuterLcm, RateLimitedPublishesEveryNewBest) {
  const std::string path = temp_log("rate");
  SearchSummary r;
  {
    LcmProgressOptions o;
    o.url = "file://" + path + "?mode=w";
    o.rate_hz = 1e-6;  // effectively: the first message and every new best only
    LcmProgressSink sink(o);
    ASSERT_TRUE(sink.good());
    OuterSearchOptions so;
    so.strategy = "sbplx";
    r = run_outer_search(seed_problem(), so, &sink);
    EXPECT_EQ(sink.stats().progress_seen, r.evaluations);
  }
  const Decoded d = read_log(path);
  EXPECT_EQ(d.undecodable, 0);
  EXPECT_LT(static_cast<std::int64_t>(d.progress.size()), r.evaluations);
  EXPECT_GT(d.progress.size(), 1u);
  EXPECT_TRUE(d.progress.front().run_start);
  for (std::size_t i = 1; i < d.progress.size(); ++i) {
    EXPECT_TRUE(d.progress[i].new_best);
    EXPECT_FALSE(d.progress[i].run_start);
  }
  ASSERT_EQ(d.results.size(), 1u);
  EXPECT_EQ(d.progress.back().total_energy, d.results.front().total_energy);
  std::filesystem::remove(path);
}

TEST(OuterLcm, MemqOpens) {
  LcmProgressOptions o;
  o.url = "memq://";
  o.every_n = 1;
  LcmProgressSink sink(o);
  ASSERT_TRUE(sink.good());
  OuterSearchOptions so;
  so.strategy = "lbfgs";
  const SearchSummary r = run_outer_search(seed_problem(), so, &sink);
  ASSERT_TRUE(usable(r.status));
  EXPECT_EQ(sink.stats().progress_published, r.evaluations);
  EXPECT_EQ(sink.stats().results_published, 1);
  EXPECT_EQ(sink.stats().publish_failures, 0);
}

TEST(OuterLcm, UnopenableUrlSaysSoOnceAndTheSearchRuns) {
  std::ostringstream warn;
  LcmProgressOptions o;
  o.url = "nosuchprovider://";
  LcmProgressSink sink(o, &warn);
  EXPECT_FALSE(sink.good());
  OuterSearchOptions so;
  const SearchSummary r = run_outer_search(seed_problem(), so, &sink);
  EXPECT_TRUE(usable(r.status));
  const std::string text = warn.str();
  EXPECT_NE(text.find("not broadcasting"), std::string::npos) << text;
  EXPECT_EQ(text.find("not broadcasting"), text.rfind("not broadcasting")) << text;
  EXPECT_EQ(sink.stats().progress_published, 0);
}

// ---- events straight into the sink: what a viewer sees ----------------------------------------

ProgressEvent two_train_event(const std::string& run, std::int64_t evaluation, bool feasible) {
  ProgressEvent e;
  e.run_id = run;
  e.strategy = "test";
  e.evaluation = e.start_evaluation = evaluation;
  e.s = {0.0, 1200.0, 3000.0 + evaluation, 5400.0, 7200.0, 8400.0};
  e.feasible = feasible;
  if (feasible) {
    e.leader_energy = 4000.0 + evaluation;
    e.follower_energy = 5000.0;
    e.total_energy = e.leader_energy + e.follower_energy;
  } else {
    e.violation_s = 12.5;
  }
  e.elapsed_s = 0.01 * static_cast<double>(evaluation);
  e.timestamp_us = 1'700'000'000'000'000 + 10'000 * evaluation;
  return e;
}

Decoded publish(const std::string& name, const std::vector<ProgressEvent>& events,
                const std::vector<ResultEvent>& results, LcmProgressOptions o) {
  const std::string path = temp_log(name);
  {
    o.url = "file://" + path + "?mode=w";
    LcmProgressSink sink(o);
    EXPECT_TRUE(sink.good());
    for (const ProgressEvent& e : events) sink.on_progress(e);
    for (const ResultEvent& r : results) sink.on_result(r);
  }
  Decoded d = read_log(path);
  EXPECT_EQ(d.undecodable, 0);
  std::filesystem::remove(path);
  return d;
}

LcmProgressOptions every_evaluation() {
  LcmProgressOptions o;
  o.every_n = 1;
  return o;
}

// v1 published 0.0 for an infeasible evaluation, so a chart of total_energy dropped to 0; lcm-spy
// adds no point for NaN.
TEST(OuterLcm, InfeasibleEvaluationsPublishNoEnergy) {
  ProgressEvent first = two_train_event("r", 1, false);
  ProgressEvent second = two_train_event("r", 2, true);
  second.new_best = second.has_best = true;
  second.best_total_energy = second.total_energy;
  ProgressEvent third = two_train_event("r", 3, false);
  third.has_best = true;
  third.best_total_energy = second.total_energy;
  const Decoded d = publish("infeasible", {first, second, third}, {}, every_evaluation());
  ASSERT_EQ(d.progress.size(), 3u);
  for (const ttsep::progress_v2_t& m : {d.progress[0], d.progress[2]}) {
    EXPECT_FALSE(m.feasible);
    EXPECT_TRUE(std::isnan(m.total_energy));
    ASSERT_EQ(m.train_energy.size(), 2u);
    EXPECT_TRUE(std::isnan(m.train_energy[0]));
    EXPECT_TRUE(std::isnan(m.train_energy[1]));
    EXPECT_EQ(m.violation_s, 12.5);
  }
  EXPECT_FALSE(d.progress[0].has_best);
  EXPECT_TRUE(std::isnan(d.progress[0].best_total_energy));  // no best yet: no point either
  EXPECT_EQ(d.progress[1].total_energy, 9002.0);
  EXPECT_EQ(d.progress[1].train_energy, (std::vector<double>{4002.0, 5000.0}));
  EXPECT_EQ(d.progress[2].best_total_energy, 9002.0);
}

TEST(OuterLcm, FleetEventsKeepEveryTrainAndPair) {
  ProgressEvent e = two_train_event("fleet", 1, true);
  e.scenario = "three";
  e.train_names = {"a", "b", "c"};
  e.pair_s = {{0, 100, 200, 300, 400, 500}, {0, 150, 250, 350, 450, 550}};
  e.train_energy = {10.0, 20.0, 30.0};
  e.total_energy = 60.0;
  ResultEvent r;
  r.run_id = "fleet";
  r.scenario = "three";
  r.status = "converged";
  r.feasible = true;
  r.total_energy = 60.0;
  r.train_names = e.train_names;
  r.pair_s = e.pair_s;
  r.train_energy = e.train_energy;
  r.train_profiles.resize(3);
  for (int i = 0; i < 3; ++i) {
    r.train_profiles[i].x_m = {0.0, 500.0 * (i + 1), 1000.0};
    r.train_profiles[i].v_mps = {0.0, 10.0, 0.0};
    r.train_profiles[i].t_s = {0.0, 50.0, 100.0};
  }
  r.train_profiles[2].x_m.push_back(2000.0);  // a ragged profile is cut to its shortest array
  LcmProgressOptions o = every_evaluation();
  o.scenario = "not this";
  const Decoded d = publish("fleet", {e}, {r}, o);
  ASSERT_EQ(d.progress.size(), 1u);
  const ttsep::progress_v2_t& m = d.progress[0];
  EXPECT_EQ(m.scenario, "three");
  EXPECT_EQ(m.n_trains, 3);
  EXPECT_EQ(m.train_names, e.train_names);
  EXPECT_EQ(m.train_energy, e.train_energy);
  EXPECT_EQ(m.total_energy, 60.0);
  EXPECT_EQ(m.n_pairs, 2);
  EXPECT_EQ(m.n_s, 6);
  EXPECT_EQ(m.s, e.pair_s);
  ASSERT_EQ(d.results.size(), 1u);
  const ttsep::result_v2_t& res = d.results[0];
  EXPECT_EQ(res.n_trains, 3);
  EXPECT_EQ(res.s, e.pair_s);
  ASSERT_EQ(res.trains.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(res.trains[i].name, e.train_names[i]);
    EXPECT_EQ(res.trains[i].energy, e.train_energy[i]);
    EXPECT_EQ(res.trains[i].n_points, 3);
    EXPECT_EQ(res.trains[i].x_m[1], 500.0 * (i + 1));
  }
}

// The encoder reads n_trains entries of every array: whatever a producer leaves short is padded
// (names "train i", energies NaN, times NaN), never read past its end.
TEST(OuterLcm, ShortArraysArePaddedToTheTrainCount) {
  ProgressEvent e = two_train_event("pad", 1, true);
  e.train_names = {"a", "b", "c"};
  e.train_energy = {1.0, 2.0};
  e.pair_s = {{0, 1, 2, 3}, {0, 1, 2}};
  const Decoded d = publish("pad", {e}, {}, every_evaluation());
  ASSERT_EQ(d.progress.size(), 1u);
  const ttsep::progress_v2_t& m = d.progress[0];
  EXPECT_EQ(m.n_trains, 3);
  ASSERT_EQ(m.train_energy.size(), 3u);
  EXPECT_EQ(m.train_energy[1], 2.0);
  EXPECT_TRUE(std::isnan(m.train_energy[2]));
  EXPECT_EQ(m.n_s, 4);
  EXPECT_TRUE(std::isnan(m.s[1][3]));
  ProgressEvent unnamed = two_train_event("pad2", 1, true);
  unnamed.train_energy = {1.0, 2.0, 3.0};
  const Decoded u = publish("unnamed", {unnamed}, {}, every_evaluation());
  ASSERT_EQ(u.progress.size(), 1u);
  EXPECT_EQ(u.progress[0].train_names, (std::vector<std::string>{"train 1", "train 2", "train 3"}));
}

// A second run through the same sink: rate-limited to nothing, its first evaluation is still
// published, marked run_start, with its own run_start_utime and elapsed_s from 0 again.
TEST(OuterLcm, ANewRunIsPublishedAndMarked) {
  std::vector<ProgressEvent> events;
  for (int i = 1; i <= 5; ++i) events.push_back(two_train_event("run-a", i, true));
  for (int i = 1; i <= 5; ++i) {
    ProgressEvent e = two_train_event("run-b", i, true);
    e.timestamp_us += 60'000'000;  // a minute later
    events.push_back(e);
  }
  LcmProgressOptions o;
  o.rate_hz = 1e-6;
  o.publish_new_best = false;
  const Decoded d = publish("runs", events, {}, o);
  ASSERT_EQ(d.progress.size(), 2u);
  const ttsep::progress_v2_t &a = d.progress[0], &b = d.progress[1];
  EXPECT_EQ(a.run_id, "run-a");
  EXPECT_EQ(b.run_id, "run-b");
  EXPECT_TRUE(a.run_start);
  EXPECT_TRUE(b.run_start);
  EXPECT_EQ(b.evaluation, 1);
  EXPECT_EQ(b.elapsed_s, 0.01);
  // timestamp - elapsed: the run's start, 1.7e15 us for run-a, a minute later for run-b
  EXPECT_EQ(a.run_start_utime, 1'700'000'000'000'000);
  EXPECT_EQ(b.run_start_utime, 1'700'000'060'000'000);
}

// A result with nothing usable (invalid input before any evaluation) still decodes: two trains,
// no energies, no times, no profiles.
TEST(OuterLcm, ResultWithoutASolutionDecodes) {
  ResultEvent r;
  r.run_id = "bad";
  r.status = "invalid_input";
  r.message = "xtol_rel = 0";
  r.wall_s = 0.5;
  r.timestamp_us = 2'000'000;
  const Decoded d = publish("nothing", {}, {r}, every_evaluation());
  ASSERT_EQ(d.results.size(), 1u);
  const ttsep::result_v2_t& m = d.results[0];
  EXPECT_EQ(m.status, "invalid_input");
  EXPECT_TRUE(std::isnan(m.total_energy));
  EXPECT_EQ(m.n_trains, 2);
  EXPECT_EQ(m.n_pairs, 0);
  EXPECT_EQ(m.n_s, 0);
  EXPECT_EQ(m.run_start_utime, 1'500'000);
  for (const ttsep::train_result_t& t : m.trains) {
    EXPECT_TRUE(std::isnan(t.energy));
    EXPECT_EQ(t.n_points, 0);
  }
}

// A real fleet run (three trains through the fleet search): every pair's times, every train's
// energy and profile arrive, and they add up.
TEST(OuterLcm, AFleetRunDecodes) {
  FleetLine f;
  f.track.signals_m = {0.0, 1500.0, 3200.0, 4400.0, 6600.0, 8300.0, 10000.0};
  Train t;
  t.power_w_per_kg = 1.5;
  t.brake_mps2 = 0.6;
  t.r0_mps2 = 8e-3;
  t.r1_per_s = 2e-4;
  t.r2_per_m = 4e-5;
  for (int i = 0; i < 3; ++i) f.trains.push_back({"t" + std::to_string(i + 1), t, 150.0 * i, 640.0 - 40.0 * i});
  const SeparationProblem problem(f);
  const std::string path = temp_log("fleet_run");
  SearchSummary r;
  {
    LcmProgressOptions o;
    o.url = "file://" + path + "?mode=w";
    o.every_n = 1;
    LcmProgressSink sink(o);
    ASSERT_TRUE(sink.good());
    OuterSearchOptions so;
    so.strategy = "slsqp";
    so.scenario = "three-equal";
    r = run_outer_search(problem, so, &sink);
  }
  ASSERT_TRUE(usable(r.status)) << r.short_report();
  const Decoded d = read_log(path);
  std::filesystem::remove(path);
  EXPECT_EQ(d.undecodable, 0);
  ASSERT_EQ(static_cast<std::int64_t>(d.progress.size()), r.evaluations);
  for (const ttsep::progress_v2_t& m : d.progress) {
    EXPECT_EQ(m.scenario, "three-equal");
    ASSERT_EQ(m.n_trains, 3);
    EXPECT_EQ(m.train_names, (std::vector<std::string>{"t1", "t2", "t3"}));
    ASSERT_EQ(m.n_pairs, 2);
    ASSERT_EQ(m.n_s, 8);
    EXPECT_EQ(m.s[1][1], 150.0 + 150.0);  // pair (t2, t3): s_1 is t3's departure
    EXPECT_EQ(m.s[0][6], 640.0);          // pair (t1, t2): s_n is t1's arrival
    if (m.feasible) {
      EXPECT_DOUBLE_EQ(m.total_energy, m.train_energy[0] + m.train_energy[1] + m.train_energy[2]);
    } else {
      EXPECT_TRUE(std::isnan(m.total_energy));
      EXPECT_TRUE(std::isnan(m.train_energy[2]));
    }
  }
  ASSERT_EQ(d.results.size(), 1u);
  const ttsep::result_v2_t& res = d.results[0];
  EXPECT_EQ(res.total_energy, r.best.total_energy);
  ASSERT_EQ(res.trains.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(res.trains[i].energy, r.best.train_energy[i]);
    EXPECT_GT(res.trains[i].n_points, 10);
    EXPECT_DOUBLE_EQ(res.trains[i].x_m.back(), 10000.0);
    EXPECT_DOUBLE_EQ(res.trains[i].t_s.back(), f.trains[i].arrive_s());
  }
}

}  // namespace
