// Inner-solver benchmarks: one evaluation of J_1(s) + J_2(s) on the seed's example, and the
// growth of one train's solve with the number of sections.
// Run: build/bench/bench_inner --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "bench/bench_lines.hpp"
#include "inner/fastest_run.hpp"
#include "inner/single_train_solver.hpp"

namespace {

using namespace ttsep;

void BM_SeedTwoTrainEvaluation(benchmark::State& state) {
  const Train tr{3.0, 0.3, 6.75e-3, 0.0, 5e-5};
  const Track tk{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
  const std::vector<double> s{0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0};
  const TimeWindows lead = TimeWindows::leader({s.begin(), s.begin() + 5});
  const TimeWindows follow = TimeWindows::follower(s);
  const SingleTrainSolver solver;
  for (auto _ : state) {
    const double j = solver.solve(tr, tk, lead).energy + solver.solve(tr, tk, follow).energy;
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_SeedTwoTrainEvaluation)->Unit(benchmark::kMicrosecond);

// As inside an outer search: each evaluation moves the free times a little and restarts
// both trains from the previous evaluation's strategies, either as new results from their warm
// starts (solve) or re-solved in place (SingleTrainSolver::resolve: the new result takes over
// the old one's storage, as an evaluation loop that keeps one strategy per train would). Both
// give the same answers.
void seed_two_train_warm_loop(benchmark::State& state, bool in_place) {
  const Train tr{3.0, 0.3, 6.75e-3, 0.0, 5e-5};
  const Track tk{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
  std::vector<double> s{0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0};
  const SingleTrainSolver solver;
  Strategy lead = solver.solve(tr, tk, TimeWindows::leader({s.begin(), s.begin() + 5}));
  Strategy follow = solver.solve(tr, tk, TimeWindows::follower(s));
  long k = 0;
  for (auto _ : state) {
    std::vector<double> t = s;
    t[2] += 5.0 * std::sin(0.7 * static_cast<double>(k));
    t[3] += 5.0 * std::cos(0.3 * static_cast<double>(k++));
    const TimeWindows lw = TimeWindows::leader({t.begin(), t.begin() + 5});
    const TimeWindows fw = TimeWindows::follower(t);
    if (in_place) {
      solver.resolve(tr, tk, lw, lead);
      solver.resolve(tr, tk, fw, follow);
    } else {
      lead = solver.solve(tr, tk, lw, lead.warm_start);
      follow = solver.solve(tr, tk, fw, follow.warm_start);
    }
    benchmark::DoNotOptimize(lead.energy + follow.energy);
  }
}
void BM_SeedTwoTrainEvaluationWarm(benchmark::State& state) { seed_two_train_warm_loop(state, false); }
BENCHMARK(BM_SeedTwoTrainEvaluationWarm)->Unit(benchmark::kMicrosecond);
void BM_SeedTwoTrainEvaluationWarmInPlace(benchmark::State& state) { seed_two_train_warm_loop(state, true); }
BENCHMARK(BM_SeedTwoTrainEvaluationWarmInPlace)->Unit(benchmark::kMicrosecond);

using bench::Line;
using bench::make_line;

void BM_SingleTrainSections(benchmark::State& state) {
  const Line l = make_line(static_cast<int>(state.range(0)));
  const SingleTrainSolver solver;
  Strategy st;
  for (auto _ : state) {
    st = solver.solve(l.train, l.track, l.windows);
    benchmark::DoNotOptimize(st.energy);
  }
  state.counters["active"] = static_cast<double>(st.active.size());
  state.counters["ok"] = st.ok() ? 1.0 : 0.0;
  state.SetComplexityN(state.range(0));
}
// The same lines re-solved after every window moved by up to 0.01 % of its slack over the
// fastest run, from the previous strategy: the cost an outer search pays per evaluation
// near its end, where the active set no longer changes. (Larger moves change the active
// set, and each window that enters or leaves costs about one cold pin.)
void BM_SingleTrainSectionsWarm(benchmark::State& state) {
  const Line l = make_line(static_cast<int>(state.range(0)));
  const SingleTrainSolver solver;
  Strategy st = solver.solve(l.train, l.track, l.windows);
  long k = 0;
  for (auto _ : state) {
    TimeWindows w = l.windows;
    for (size_t j = 1; j + 1 < w.latest_s.size(); ++j)
      w.latest_s[j] += 1e-4 * (w.latest_s[j] - l.fastest_s[j]) * std::sin(0.37 * static_cast<double>(j + k));
    ++k;
    st = solver.solve(l.train, l.track, w, st.warm_start);
    benchmark::DoNotOptimize(st.energy);
  }
  state.counters["active"] = static_cast<double>(st.active.size());
  state.counters["ok"] = st.ok() ? 1.0 : 0.0;
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_SingleTrainSectionsWarm)->Arg(4)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond)->Complexity();

BENCHMARK(BM_SingleTrainSections)->Arg(4)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond)->Complexity();

}  // namespace

BENCHMARK_MAIN();
