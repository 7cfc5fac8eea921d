// The cases of bench/bench_inner.cpp as a plain loop, for instruction counts (valgrind
// --tool=callgrind): `inner_driver CASE REPS` solves case CASE REPS times after its setup.
// The per-solve count is the difference of two runs' totals divided by the difference of
// their REPS (the setup cancels). Cases: seed_warm, seed_warm_inplace (the strategies
// re-solved in place, SingleTrainSolver::resolve), seed_cold, line4_cold, line64_cold,
// line64_warm, line64_warm_inplace. Prints a checksum of the energies so that the work is not optimised away.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "bench/bench_lines.hpp"
#include "inner/fastest_run.hpp"
#include "inner/single_train_solver.hpp"

namespace {

using namespace ttsep;

using bench::Line;
using bench::make_line;

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: inner_driver CASE REPS\n");
    return 2;
  }
  const std::string c = argv[1];
  const long reps = std::atol(argv[2]);
  const SingleTrainSolver solver;
  double sum = 0.0;
  int failures = 0;
  if (c == "seed_warm" || c == "seed_warm_inplace" || c == "seed_cold") {
    const Train tr{3.0, 0.3, 6.75e-3, 0.0, 5e-5};
    const Track tk{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
    const std::vector<double> s{0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0};
    Strategy lead = solver.solve(tr, tk, TimeWindows::leader({s.begin(), s.begin() + 5}));
    Strategy follow = solver.solve(tr, tk, TimeWindows::follower(s));
    for (long k = 0; k < reps; ++k) {
      std::vector<double> t = s;
      if (c == "seed_warm") {
        t[2] += 5.0 * std::sin(0.7 * static_cast<double>(k));
        t[3] += 5.0 * std::cos(0.3 * static_cast<double>(k));
        lead = solver.solve(tr, tk, TimeWindows::leader({t.begin(), t.begin() + 5}), lead.warm_start);
        follow = solver.solve(tr, tk, TimeWindows::follower(t), follow.warm_start);
      } else if (c == "seed_warm_inplace") {
        t[2] += 5.0 * std::sin(0.7 * static_cast<double>(k));
        t[3] += 5.0 * std::cos(0.3 * static_cast<double>(k));
        solver.resolve(tr, tk, TimeWindows::leader({t.begin(), t.begin() + 5}), lead);
        solver.resolve(tr, tk, TimeWindows::follower(t), follow);
      } else {
        lead = solver.solve(tr, tk, TimeWindows::leader({t.begin(), t.begin() + 5}));
        follow = solver.solve(tr, tk, TimeWindows::follower(t));
      }
      failures += !lead.ok() + !follow.ok();
      sum += lead.energy + follow.energy;
    }
  } else if (c == "line4_cold" || c == "line64_cold" || c == "line64_warm" ||
             c == "line64_warm_inplace") {
    const Line l = make_line(c == "line4_cold" ? 4 : 64);
    Strategy st = solver.solve(l.train, l.track, l.windows);
    for (long k = 0; k < reps; ++k) {
      if (c == "line64_warm" || c == "line64_warm_inplace") {
        TimeWindows w = l.windows;
        for (size_t j = 1; j + 1 < w.latest_s.size(); ++j)
          w.latest_s[j] +=
              1e-4 * (w.latest_s[j] - l.fastest_s[j]) * std::sin(0.37 * static_cast<double>(j + k));
        if (c == "line64_warm") {
          st = solver.solve(l.train, l.track, w, st.warm_start);
        } else {
          solver.resolve(l.train, l.track, w, st);
        }
      } else {
        st = solver.solve(l.train, l.track, l.windows);
      }
      failures += !st.ok();
      sum += st.energy;
    }
  } else {
    std::fprintf(stderr, "unknown case %s\n", c.c_str());
    return 2;
  }
  std::printf("%s %ld: checksum %.17g, %d not optimal\n", c.c_str(), reps, sum, failures);
  return 0;
}
