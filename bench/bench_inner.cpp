// Inner-solver benchmarks: one evaluation of J_1(s) + J_2(s) on the seed's example, and the
// growth of one train's solve with the number of sections.
// Run: build/bench/bench_inner --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <random>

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

// A line of n sections of 1.5-3 km, a journey 30 % above the fastest, and a latest time at
// every fourth signal a third of the way from the unconstrained run's time to the fastest.
struct Line {
  Train train{3.0, 0.3, 6.75e-3, 1e-4, 5e-5};
  Track track;
  TimeWindows windows;
};

Line make_line(int n) {
  std::mt19937_64 rng(n);
  std::uniform_real_distribution<double> len(1500.0, 3000.0);
  Line l;
  l.track.signals_m = {0.0};
  for (int j = 0; j < n; ++j) l.track.signals_m.push_back(l.track.signals_m.back() + len(rng));
  const FastestRun fr = fastest_run(PhaseIntegrals(l.train), l.track);
  const double total = 1.3 * fr.journey_time_s();
  const Strategy alone =
      SingleTrainSolver().solve(l.train, l.track, TimeWindows::unconstrained(n, 0.0, total));
  l.windows = TimeWindows::unconstrained(n, 0.0, total);
  for (int j = 4; j < n; j += 4) {
    l.windows.latest_s[j] = alone.signal_times_s[j] - (alone.signal_times_s[j] - fr.signal_times_s[j]) / 3.0;
  }
  return l;
}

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
BENCHMARK(BM_SingleTrainSections)->Arg(4)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond)->Complexity();

}  // namespace

BENCHMARK_MAIN();
