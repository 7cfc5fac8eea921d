// Writes the outer benchmark's scenario suite (bench/scenarios/*.toml). Run once; the files are
// committed, so neither CI nor scripts/bench-outer.sh needs this program (it documents how the
// files were made and regenerates them exactly):
//   build/bench/make_scenarios bench/scenarios
//
// Suite: the seed's example, and lines of 16, 64 and 256 sections of 1.5-3 km with two
// different trains (power, brake, r0, r1 > 0, r2 drawn per line; the follower has 0-40 % more
// power), journey times 10-25 % above each train's fastest run (the follower's chosen so that
// the unconstrained runs conflict most at intermediate signals, below), and a tight and a
// loose headway. The headway is measured from the earliest feasible departure of the
// follower between d_min, below which no appointed times exist, and d_free, from which the two
// trains' unconstrained runs keep the separation by themselves (the separation binds in
// between): tight departs at d_min + 0.3 (d_free - d_min), loose at d_min + 0.8 (d_free - d_min).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/scenario.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "inner/single_train_solver.hpp"

namespace {

using namespace ttsep;

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

std::string percent(double ratio) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", 100.0 * (ratio - 1.0));
  return buffer;
}

std::string train_toml(const Train& t) {
  return "power = " + number(t.power_w_per_kg) + "\nbrake = " + number(t.brake_mps2) +
         "\nresistance = [" + number(t.r0_mps2) + ", " + number(t.r1_per_s) + ", " +
         number(t.r2_per_m) + "]\n";
}

// Earliest departure s_1 of the follower for which appointed times exist: the leader must
// have passed x_j before the follower can be at x_{j-1} on its latest run, for j = 1..n
// (at j = n the leader's time is T_1), and the leader must have passed x_1 at s_1.
double earliest_follower_departure(const FastestRun& lead, const FastestRun& follow, double t1,
                                   double t2) {
  const std::size_t n = lead.signal_times_s.size() - 1;
  const double follower_slack = t2 - follow.journey_time_s();
  double d = lead.signal_times_s[1];
  for (std::size_t j = 1; j <= n; ++j) {
    const double leader_at = j == n ? t1 : lead.signal_times_s[j];
    d = std::max(d, leader_at - follow.signal_times_s[j - 1] - follower_slack);
  }
  return d;
}

// Writes lineN-tight.toml and lineN-loose.toml when, for this seed, the unconstrained runs
// conflict at an intermediate signal more than at x_1 and x_n; returns false otherwise.
bool write_line(const std::string& dir, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  Track track;
  track.signals_m = {0.0};
  for (int j = 0; j < n; ++j) {
    track.signals_m.push_back(std::round(track.signals_m.back() + uniform(1500.0, 3000.0)));
  }
  auto train = [&](double power) {
    Train t;
    t.power_w_per_kg = std::round(power * 100.0) / 100.0;
    t.brake_mps2 = std::round(uniform(0.3, 0.6) * 100.0) / 100.0;
    t.r0_mps2 = std::round(uniform(0.006, 0.012) * 1e4) / 1e4;
    t.r1_per_s = std::round(uniform(5e-5, 2e-4) * 1e6) / 1e6;
    t.r2_per_m = std::round(uniform(1.5e-5, 4e-5) * 1e7) / 1e7;
    return t;
  };
  const Train leader = train(uniform(0.7, 1.2));
  const Train follower = train(leader.power_w_per_kg * uniform(1.0, 1.4));
  const FastestRun lead = fastest_run(PhaseIntegrals(leader), track);
  const FastestRun follow = fastest_run(PhaseIntegrals(follower), track);
  // The journey times: of T_i = (1.10, 1.11, .., 1.25) tau_i, the pair where the separation of
  // the two unconstrained runs is worst at an intermediate signal relative to the first and
  // last ones (a conflict at x_1 or x_n only concerns the fixed times s_1, s_n; the benchmark
  // needs conflicts the free times can trade). f_j = t_1(x_j) - t_2(x_{j-1}) is the follower's
  // departure from which the separation at signal j holds unconstrained.
  const SingleTrainSolver solver;
  std::vector<Strategy> leads, follows;
  for (int k = 0; k <= 15; ++k) {
    const double r = 1.10 + 0.01 * k;
    leads.push_back(solver.solve(leader, track,
                                 TimeWindows::unconstrained(n, 0.0, std::round(lead.journey_time_s() * r))));
    follows.push_back(solver.solve(follower, track,
                                   TimeWindows::unconstrained(n, 0.0, std::round(follow.journey_time_s() * r))));
  }
  double t1 = 0.0, t2 = 0.0, best_margin = -INFINITY, d_free = 0.0;
  for (const Strategy& a : leads) {
    for (const Strategy& b : follows) {
      if (!a.ok() || !b.ok()) continue;
      std::vector<double> f(static_cast<std::size_t>(n) + 1, 0.0);
      for (std::size_t j = 1; j <= static_cast<std::size_t>(n); ++j) {
        f[j] = a.signal_times_s[j] - b.signal_times_s[j - 1];
      }
      const double interior = *std::max_element(f.begin() + 2, f.end() - 1);
      const double margin = interior - std::max(f[1], f.back());
      if (margin > best_margin) {
        best_margin = margin;
        t1 = a.signal_times_s.back();
        t2 = b.signal_times_s.back();
        d_free = *std::max_element(f.begin() + 1, f.end());
      }
    }
  }
  if (t1 == 0.0 || !(best_margin > 1.0)) return false;
  const bool faster_follower = t2 < t1;
  const double d_min = earliest_follower_departure(lead, follow, t1, t2);
  for (const auto& [label, factor] : {std::pair{"tight", 0.3}, std::pair{"loose", 0.8}}) {
    const std::string name = "line" + std::to_string(n) + "-" + label;
    const double depart = std::ceil(d_min + factor * (d_free - d_min));
    std::string signals;
    for (double x : track.signals_m) signals += (signals.empty() ? "" : ", ") + number(x);
    std::ofstream out(dir + "/" + name + ".toml");
    out << "# Generated by bench/make_scenarios.cpp (seed " << seed << "): " << n
        << " sections of 1.5-3 km, " << (faster_follower ? "a quicker follower" : "a slower follower")
        << ",\n# journey times " << percent(t1 / lead.journey_time_s()) << " % and "
        << percent(t2 / follow.journey_time_s())
        << " % above the fastest runs; the follower departs at d_min + " << factor
        << " (d_free - d_min),\n# d_min = " << number(d_min)
        << " s the earliest feasible departure, d_free = " << number(d_free)
        << " s the earliest where the trains' unconstrained runs keep the separation.\n";
    out << "name = \"" << name << "\"\n[track]\nsignals = [" << signals << "]\n";
    out << "[leader]\n" << train_toml(leader) << "journey_time = " << number(t1) << "\n";
    out << "[follower]\n" << train_toml(follower) << "depart = " << number(depart)
        << "\njourney_time = " << number(t2) << "\n";
    if (!out) throw std::runtime_error("cannot write " + dir + "/" + name + ".toml");
    std::cout << name << ": d_min " << d_min << " s, d_free " << d_free << " s, depart " << depart << " s, T1 " << t1
              << " s, T2 " << t2 << " s\n";
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_scenarios DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  {
    std::ofstream seed(dir + "/seed.toml");
    seed << "# The seed paper's example (= ttsep's embedded default scenario).\n"
         << app::default_scenario_toml();
    if (!seed) {
      std::cerr << "make_scenarios: cannot write " << dir << "/seed.toml\n";
      return 1;
    }
  }
  try {
    // The first seed from n on whose line has an intermediate conflict.
    for (int n : {16, 64, 256}) {
      std::uint64_t seed = static_cast<std::uint64_t>(n);
      while (!write_line(dir, n, seed)) {
        if (++seed > static_cast<std::uint64_t>(n) + 200) {
          throw std::runtime_error(std::to_string(n) + " sections: no seed with an intermediate conflict");
        }
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "make_scenarios: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
