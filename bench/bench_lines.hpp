#pragma once
// The synthetic lines of the inner-solver benchmarks, shared by bench/bench_inner.cpp (timings)
// and bench/inner_driver.cpp (instruction counts), so both measure the same cases.

#include <random>
#include <vector>

#include "inner/fastest_run.hpp"
#include "inner/single_train_solver.hpp"

namespace ttsep::bench {

// A line of n sections of 1.5-3 km, a journey 30 % above the fastest, and a latest time at
// every signal that asks for a little more speed early on than the unconstrained run has
// (half-way between the fastest and the unconstrained time at the start, the unconstrained
// time at the end): hold speeds fall block by block, as for a leading train, and about
// four in five windows end up active.
struct Line {
  Train train{3.0, 0.3, 6.75e-3, 1e-4, 5e-5};
  Track track;
  TimeWindows windows;
  std::vector<double> fastest_s;
};

inline Line make_line(int n) {
  std::mt19937_64 rng(n);
  std::uniform_real_distribution<double> len(1500.0, 3000.0);
  Line l;
  l.track.signals_m = {0.0};
  for (int j = 0; j < n; ++j) l.track.signals_m.push_back(l.track.signals_m.back() + len(rng));
  const FastestRun fr = fastest_run(PhaseIntegrals(l.train), l.track);
  l.fastest_s = fr.signal_times_s;
  const double total = 1.3 * fr.journey_time_s();
  const Strategy alone =
      SingleTrainSolver().solve(l.train, l.track, TimeWindows::unconstrained(n, 0.0, total));
  l.windows = TimeWindows::unconstrained(n, 0.0, total);
  for (int j = 1; j < n; ++j) {
    const double q = l.track.signals_m[j] / l.track.length_m();
    l.windows.latest_s[j] = fr.signal_times_s[j] +
                            (alone.signal_times_s[j] - fr.signal_times_s[j]) * (0.5 + 0.5 * q * q);
  }
  return l;
}

}  // namespace ttsep::bench
