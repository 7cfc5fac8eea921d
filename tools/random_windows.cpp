// ttsep_random_windows: the inner solver's random campaign (issue 13, part 1).
//
// Samples two-train scenarios and, for each, appointed-time vectors s_0..s_{n+1} that lie inside
// the feasibility bounds of README "How the search is set up" (unshrunk): each free s_j in
// [max(tau_1(x_j), s_1), min(s_{n+1} - tau_2(x_n) + tau_2(x_{j-1}), s_n)], strictly increasing.
// Every such vector is feasible for both trains (the leader's fastest run meets its latest
// times, the follower's latest run, a wait at x_0 then its fastest run, its earliest times), so
// both inner solves must end `optimal`; on a vector exactly on a bound `infeasible` is accepted
// too when its violation is within the solver's window tolerance. Anything else is a failure:
// it is counted per class and written out as a scenario TOML (README "Scenario files") that
// `ttsep solve FILE` reproduces. Every optimal answer is checked independently and cheaply
// (signal times inside the windows, departure and arrival, energy at least the train alone,
// sensitivities of the right sign), and every --forward-every-th one by integrating its controls
// forward (tests/forward_integration.hpp).
//
// Results depend on --seed, --scenarios and --sets only, never on --threads: scenario k is
// drawn from its own generator seeded by (seed, k). Each failure is also tested against the
// one documented class of unsolved input (known_class(), from the failing solve's message and
// the window's distance to its bound); with --allow-known those do not fail the run.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "app/scenario.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "inner/single_train_solver.hpp"
#include "tests/forward_integration.hpp"

namespace {

using namespace ttsep;

// How the free times of one window set are drawn (each inside the unshrunk bounds).
enum class Mode { kUniform, kWithin1ms, kWithin1s, kOnBound, kNearEqual };
constexpr Mode kModes[] = {Mode::kUniform, Mode::kWithin1ms, Mode::kWithin1s, Mode::kOnBound,
                           Mode::kNearEqual};
const char* to_string(Mode m) {
  switch (m) {
    case Mode::kUniform: return "uniform";
    case Mode::kWithin1ms: return "within_1ms";
    case Mode::kWithin1s: return "within_1s";
    case Mode::kOnBound: return "on_bound";
    case Mode::kNearEqual: return "near_equal";
  }
  return "?";
}

struct Options {
  std::uint64_t seed = 1;
  int first_scenario = 0;  // scenarios first_scenario .. first_scenario + scenarios - 1
  int scenarios = 500;
  int sets = 200;  // window sets per scenario
  int threads = 2;
  int forward_every = 50;  // forward-integrate every k-th optimal answer (0: never)
  int max_reproducers = 200;
  std::string out_dir;  // reproducer TOMLs; empty: none written
  std::string json_path = "-";
  std::string csv_path;  // one row per failure; empty: none
  std::string answers_path;  // one row per solve (status, energy); empty: none
  // Failures of the documented class (known_class()) do not fail the run: counted apart.
  bool allow_known = false;
};

struct Line {
  Track track;
  Train leader, follower;
  double t1 = 0.0, depart = 0.0, t2 = 0.0;
  FastestRun fast1, fast2;
  std::vector<double> lo, hi;  // bounds of s_j, indexed by j (2..n-1 used)
  std::string kind;            // what the generator chose, for the summary
};

double log_uniform(std::mt19937_64& rng, double a, double b) {
  std::uniform_real_distribution<double> u(std::log(a), std::log(b));
  return std::exp(u(rng));
}

// Inside README's supported box; r1 = 0 in about half the trains, r2 = 0 in a tenth.
Train random_train(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Train t;
  t.power_w_per_kg = 0.8 + 4.2 * u(rng);
  t.brake_mps2 = 0.15 + 0.65 * u(rng);
  t.r0_mps2 = log_uniform(rng, 1e-3, 2e-2);
  t.r1_per_s = u(rng) < 0.5 ? 0.0 : log_uniform(rng, 1e-5, 1e-3);
  t.r2_per_m = u(rng) < 0.1 ? 0.0 : log_uniform(rng, 5e-6, 2e-4);
  if (t.r1_per_s == 0.0 && t.r2_per_m == 0.0) t.r2_per_m = 3e-5;
  return t;
}

// The free times' bounds of README "How the search is set up", without the 1 ms shrink.
void compute_bounds(Line& l) {
  const int n = l.track.n_sections();
  const auto& tau1 = l.fast1.signal_times_s;
  const auto& tau2 = l.fast2.signal_times_s;
  const double s_end = l.depart + l.t2;
  l.lo.assign(n + 2, 0.0);
  l.hi.assign(n + 2, 0.0);
  for (int j = 2; j <= n - 1; ++j) {
    l.lo[j] = std::max(tau1[j], l.depart);
    l.hi[j] = std::min(s_end - tau2[n] + tau2[j - 1], l.t1);
  }
}

// Earliest follower departure for which the bounds are non-empty and the fixed times possible.
double earliest_departure(const Line& l) {
  const int n = l.track.n_sections();
  const auto& tau1 = l.fast1.signal_times_s;
  const auto& tau2 = l.fast2.signal_times_s;
  const double slack2 = l.t2 - tau2[n];
  double d = tau1[1];
  for (int j = 2; j <= n - 1; ++j) d = std::max(d, tau1[j] - slack2 - tau2[j - 1]);
  d = std::max(d, l.t1 - slack2 - tau2[n - 1]);
  return d;
}

Line random_line(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Line l;
  const int n = 3 + static_cast<int>(u(rng) * 7.0);  // 3..9 sections
  // Section lengths: mostly 1-12 km, sometimes short (100-800 m) or long (15-60 km), or mixed.
  const double pick = u(rng);
  std::string lengths;
  l.track.signals_m = {0.0};
  for (int i = 0; i < n; ++i) {
    double len;
    if (pick < 0.5) {
      len = log_uniform(rng, 1000.0, 12000.0), lengths = "medium";
    } else if (pick < 0.65) {
      len = log_uniform(rng, 100.0, 800.0), lengths = "short";
    } else if (pick < 0.8) {
      len = log_uniform(rng, 15000.0, 60000.0), lengths = "long";
    } else {
      len = log_uniform(rng, 100.0, 60000.0), lengths = "mixed";
    }
    l.track.signals_m.push_back(l.track.signals_m.back() + std::round(len * 10.0) / 10.0);
  }
  l.leader = random_train(rng);
  const bool same = u(rng) < 0.25;
  l.follower = same ? l.leader : random_train(rng);
  l.fast1 = fastest_run(PhaseIntegrals(l.leader), l.track);
  l.fast2 = fastest_run(PhaseIntegrals(l.follower), l.track);
  // Tight journeys 1.5-5 % above the fastest run (README accepts >= 1 % for any train),
  // loose ones 10-100 %.
  auto journey = [&](double tau, std::string& what) {
    const bool tight = u(rng) < 0.5;
    what += tight ? "tight" : "loose";
    const double f = tight ? 1.015 + 0.035 * u(rng) : 1.1 + 0.9 * u(rng);
    return std::round(tau * f * 1000.0) / 1000.0;
  };
  std::string j1, j2;
  l.t1 = journey(l.fast1.journey_time_s(), j1);
  l.t2 = journey(l.fast2.journey_time_s(), j2);
  // Headway: from the earliest departure to most of the way to the leader's arrival; tight
  // headways (where the separation binds hardest) are drawn more often.
  const double d_min = earliest_departure(l);
  const double w = u(rng);
  l.depart = std::round((d_min + std::max(0.0, l.t1 - d_min) * 0.9 * w * w) * 1000.0) / 1000.0;
  if (l.depart < d_min) l.depart += 0.001;
  l.kind = std::to_string(n) + " sections " + lengths + ", leader " + j1 + ", follower " + j2 +
           (same ? ", same trains" : ", mixed trains") +
           (l.leader.r1_per_s > 0.0 || l.follower.r1_per_s > 0.0 ? ", r1 > 0" : ", r1 = 0");
  compute_bounds(l);
  return l;
}

bool line_ok(const Line& l) {
  const int n = l.track.n_sections();
  if (!(l.depart >= earliest_departure(l)) || !(l.depart < l.t1)) return false;
  for (int j = 2; j <= n - 1; ++j)
    if (!(l.lo[j] < l.hi[j])) return false;
  return true;
}

// One window set in s; false when the draw is not strictly increasing (redrawn by the caller).
bool draw_times(std::mt19937_64& rng, const Line& l, Mode mode, std::vector<double>& s) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = l.track.n_sections();
  s.assign(n + 2, 0.0);
  s[0] = 0.0;
  s[1] = l.depart;
  s[n] = l.t1;
  s[n + 1] = l.depart + l.t2;
  // A bound is a proper one where it is not a fixed time (s_1 or s_n), which no free time
  // may equal. At least one free time sits at (or near) a proper bound in the bound modes.
  auto has_lo = [&](int j) { return l.lo[j] > l.depart; };
  auto has_hi = [&](int j) { return l.hi[j] < l.t1; };
  std::vector<int> proper;
  for (int j = 2; j <= n - 1; ++j)
    if (has_lo(j) || has_hi(j)) proper.push_back(j);
  const int forced =
      proper.empty() ? -1 : proper[static_cast<size_t>(u(rng) * static_cast<double>(proper.size()))];
  for (int j = 2; j <= n - 1; ++j) {
    const double lo = l.lo[j], hi = l.hi[j];
    double v = lo + (hi - lo) * u(rng);
    const bool at_bound = (j == forced || u(rng) < 0.3) && (has_lo(j) || has_hi(j));
    const bool low = has_lo(j) && (!has_hi(j) || u(rng) < 0.5);
    const double span = hi - lo;
    switch (mode) {
      case Mode::kUniform:
      case Mode::kNearEqual: break;
      case Mode::kWithin1ms:
        if (at_bound) v = low ? lo + std::min(span, 1e-3) * u(rng) : hi - std::min(span, 1e-3) * u(rng);
        break;
      case Mode::kWithin1s:
        if (at_bound) v = low ? lo + std::min(span, 1.0) * u(rng) : hi - std::min(span, 1.0) * u(rng);
        break;
      case Mode::kOnBound:
        if (at_bound) v = low ? lo : hi;
        break;
    }
    s[j] = v;
  }
  // Sorting keeps every s_j inside its bounds: both bounds increase with j.
  std::sort(s.begin() + 2, s.begin() + n);
  if (mode == Mode::kNearEqual && n >= 4) {
    // A pair of consecutive free times 1 us .. 10 ms apart, inside both bounds.
    const int j = 2 + static_cast<int>(u(rng) * (n - 3));
    const double gap = log_uniform(rng, 1e-6, 1e-2);
    const double v = s[j] + gap;
    if (v <= l.hi[j + 1] && v >= l.lo[j + 1]) s[j + 1] = v;
    std::sort(s.begin() + 2, s.begin() + n);
  }
  for (int j = 1; j <= n; ++j)
    if (!(s[j] < s[j + 1])) return false;
  return true;
}

// Distance of the free times to the nearest (unshrunk) bound, and whether one is exactly on it.
double bound_distance(const Line& l, const std::vector<double>& s, bool& on_bound) {
  const int n = l.track.n_sections();
  double d = std::numeric_limits<double>::infinity();
  on_bound = false;
  for (int j = 2; j <= n - 1; ++j) {
    d = std::min({d, s[j] - l.lo[j], l.hi[j] - s[j]});
    on_bound = on_bound || s[j] == l.lo[j] || s[j] == l.hi[j];
  }
  return d;
}

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  std::string t = buffer;
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
  return t;
}

std::string train_toml(const Train& t) {
  return "power = " + number(t.power_w_per_kg) + "\nbrake = " + number(t.brake_mps2) +
         "\nresistance = [" + number(t.r0_mps2) + ", " + number(t.r1_per_s) + ", " +
         number(t.r2_per_m) + "]\n";
}

std::string scenario_toml(const Line& l, const std::vector<double>& s, const std::string& comment) {
  std::ostringstream o;
  o << comment;
  o << "[track]\nsignals = [";
  for (size_t i = 0; i < l.track.signals_m.size(); ++i) o << (i ? ", " : "") << number(l.track.signals_m[i]);
  o << "]\n[leader]\n" << train_toml(l.leader) << "journey_time = " << number(l.t1) << "\n";
  o << "[follower]\n" << train_toml(l.follower) << "depart = " << number(l.depart)
    << "\njourney_time = " << number(l.t2) << "\n[times]\ns = [";
  for (size_t i = 0; i < s.size(); ++i) o << (i ? ", " : "") << number(s[i]);
  o << "]\n";
  return o.str();
}

// Class of one train's outcome; "optimal" is the only pass, except `infeasible` within the
// solver's window tolerance on a vector exactly on a bound.
std::string classify(const Strategy& st, bool on_bound, double window_tolerance_s) {
  switch (st.status) {
    case SolveStatus::kOptimal: return "optimal";
    case SolveStatus::kInfeasible:
      return on_bound && st.violation.seconds <= window_tolerance_s ? "infeasible_on_bound"
                                                                     : "infeasible";
    case SolveStatus::kNotConverged: return "not_converged";
    case SolveStatus::kInvalidInput: return "invalid_input";
  }
  return "other";
}

// Cheap independent checks of an optimal answer; empty when it passes.
std::string check_answer(const Strategy& st, const Train& tr, const Track& tk,
                         const TimeWindows& w, const Strategy& alone, double tol_s, bool forward) {
  const int n = tk.n_sections();
  if (!std::isfinite(st.energy) || st.energy <= 0.0) return "energy not finite and > 0";
  if (st.signal_times_s.size() != static_cast<size_t>(n + 1)) return "signal_times size";
  if (std::abs(st.signal_times_s[0] - w.depart_s) > tol_s) return "departure time";
  if (std::abs(st.signal_times_s[n] - w.arrive_s) > tol_s) return "arrival time";
  for (int j = 1; j < n; ++j) {
    const double t = st.signal_times_s[j];
    if (!(t > st.signal_times_s[j - 1])) return "signal times not increasing at " + std::to_string(j);
    if (w.has_earliest(j) && t < w.earliest_s[j] - tol_s)
      return "earliest time missed at signal " + std::to_string(j);
    if (w.has_latest(j) && t > w.latest_s[j] + tol_s)
      return "latest time missed at signal " + std::to_string(j);
    if (st.d_energy_d_earliest[j] < 0.0 || st.d_energy_d_latest[j] > 0.0)
      return "sensitivity of the wrong sign at signal " + std::to_string(j);
  }
  // The train alone is a relaxation: no window can make the run cheaper.
  if (alone.ok() && st.energy < alone.energy * (1.0 - 1e-9))
    return "energy below the train alone";
  if (forward) {
    const auto fw = testing::integrate_forward(tr, tk, st, w.depart_s);
    if (!fw.ok) return "forward integration failed";
    const double scale = w.arrive_s - w.depart_s;
    for (int j = 1; j < n; ++j)
      if (std::abs(fw.signal_times_s[j] - st.signal_times_s[j]) > 1e-6 * scale)
        return "forward integration: time at signal " + std::to_string(j);
    if (std::abs(fw.stop_position_m - tk.signals_m[n]) > 1e-6 * tk.length_m())
      return "forward integration: stop position";
    if (std::abs(fw.energy - st.energy) > 1e-6 * st.energy) return "forward integration: energy";
  }
  return "";
}

// The documented class of unsolved input (README "Inner solver: known limits",
// docs/inner-solver.md "Robustness"), by what the failing solve says and where its windows
// lie: a follower ends not_converged because the window at signal k could not be imposed;
// the first add of that window got part of the way by continuation and stalled with the
// final block after the new pin a peak (the message names the chain it reached,
// "... kE* peak, sigma after ..."); and that earliest time s_{k+1} lies within 1 ms of (not
// on) the follower's bound for it, the latest run's time at x_k. Empty: not in the class.
constexpr const char* kKnownClass = "follower_final_peak_within_1ms";

// The signal k of "could not impose the window at signal k" (-1: another message).
int unimposed_signal(const std::string& message) {
  const std::string head = "could not impose the window at signal ";
  if (message.compare(0, head.size(), head) != 0) return -1;
  try {
    return std::stoi(message.substr(head.size()));
  } catch (const std::exception&) {
    return -1;
  }
}

// How far the train's window at signal k lies inside its own bound: a leader's latest time
// s_k above its fastest run's time at x_k, a follower's earliest time s_{k+1} below its latest
// run's (a wait at x_0, then the fastest run). The follower's window at x_{n-1} is the
// leader's arrival s_n, fixed by the scenario (not one of the free times the tool's
// distance classes measure). NaN where k is not a window of the train.
double window_bound_distance(const Line& l, const std::vector<double>& s, const std::string& train,
                             int k) {
  const int n = l.track.n_sections();
  if (k < 1 || k > n - 1) return std::nan("");
  if (train == "leader") return s[k] - l.fast1.signal_times_s[k];
  return l.depart + l.t2 - l.fast2.signal_times_s[n] + l.fast2.signal_times_s[k] - s[k + 1];
}
std::string known_class(const Line& l, const std::vector<double>& s, const std::string& train,
                        const std::string& cls, const std::string& message) {
  if (train != "follower" || cls != "not_converged") return "";
  const int k = unimposed_signal(message);
  if (k < 0) return "";
  const std::string stall = "pin " + std::to_string(k) + "E, furthest ";
  const std::string peak = " " + std::to_string(k) + "E* peak, sigma after ";
  if (message.find(stall) == std::string::npos || message.find(peak) == std::string::npos)
    return "";
  const double distance_s = window_bound_distance(l, s, train, k);
  return distance_s > 0.0 && distance_s <= 1e-3 ? kKnownClass : "";
}

struct Failure {
  int scenario = 0, set = 0;
  std::string train, cls, mode, message, kind;
  std::string known;  // the documented class it falls in (empty: none)
  double window_distance_s = std::nan("");  // of the window that could not be imposed
  double distance_s = 0.0;
  std::string toml;
};

struct Tally {
  long sets = 0, solves = 0, redrawn = 0, skipped_sets = 0, skipped_lines = 0, forward_checks = 0;
  std::map<std::string, long> classes;                        // per train solve
  std::map<std::string, std::map<std::string, long>> by_mode;  // mode -> class -> count
  std::map<std::string, long> failures_by_distance;           // distance bucket -> count
  std::map<std::string, long> known;                          // documented class -> count
  std::vector<Failure> failures;
  // Every solve's answer (with --answers): to compare two builds of the solver.
  struct Answer {
    int scenario, set;
    const char* train;
    std::string status;
    double energy;
  };
  std::vector<Answer> answers;
  double seconds = 0.0;
  void add(const Tally& o) {
    sets += o.sets, solves += o.solves, redrawn += o.redrawn, skipped_sets += o.skipped_sets, skipped_lines += o.skipped_lines;
    forward_checks += o.forward_checks;
    for (auto& [k, v] : o.classes) classes[k] += v;
    for (auto& [m, c] : o.by_mode)
      for (auto& [k, v] : c) by_mode[m][k] += v;
    for (auto& [k, v] : o.failures_by_distance) failures_by_distance[k] += v;
    for (auto& [k, v] : o.known) known[k] += v;
    failures.insert(failures.end(), o.failures.begin(), o.failures.end());
    answers.insert(answers.end(), o.answers.begin(), o.answers.end());
  }
};

const char* distance_bucket(double d, bool on_bound) {
  if (on_bound) return "on_bound";
  if (d <= 1e-3) return "within_1ms";
  if (d <= 1.0) return "within_1s";
  return "interior";
}

void run_scenario(const Options& opt, int k, const SingleTrainSolver& solver, Tally& t) {
  std::seed_seq seq{static_cast<std::uint64_t>(opt.seed), static_cast<std::uint64_t>(k)};
  std::mt19937_64 rng(seq);
  Line l;
  for (int tries = 0;; ++tries) {
    l = random_line(rng);
    if (line_ok(l)) break;
    ++t.skipped_lines;
  }
  const int n = l.track.n_sections();
  const Strategy alone1 = solver.solve(l.leader, l.track, TimeWindows::unconstrained(n, 0.0, l.t1));
  const Strategy alone2 =
      solver.solve(l.follower, l.track, TimeWindows::unconstrained(n, l.depart, l.depart + l.t2));
  for (int i = 0; i < opt.sets; ++i) {
    const Mode mode = kModes[i % 5];
    std::vector<double> times;
    const std::vector<double>* s = &times;
    int draws = 0;
    bool drawn = false;
    while (!(drawn = draw_times(rng, l, mode, times)) && ++draws < 1000) ++t.redrawn;
    if (!drawn) {
      ++t.skipped_sets;
      continue;
    }
    bool on_bound = false;
    const double dist = bound_distance(l, *s, on_bound);
    ++t.sets;
    const TimeWindows w1 = TimeWindows::leader(std::vector<double>(s->begin(), s->end() - 1));
    const TimeWindows w2 = TimeWindows::follower(*s);
    const Strategy st1 = solver.solve(l.leader, l.track, w1);
    const Strategy st2 = solver.solve(l.follower, l.track, w2);
    const struct {
      const char* name;
      const Strategy& st;
      const Train& tr;
      const TimeWindows& w;
      const Strategy& alone;
    } runs[] = {{"leader", st1, l.leader, w1, alone1}, {"follower", st2, l.follower, w2, alone2}};
    for (const auto& r : runs) {
      ++t.solves;
      std::string cls = classify(r.st, on_bound, solver.options().window_tolerance_s);
      std::string message = r.st.message;
      if (cls == "optimal") {
        const bool fwd = opt.forward_every > 0 && (t.solves % opt.forward_every) == 0;
        t.forward_checks += fwd;
        const std::string bad =
            check_answer(r.st, r.tr, l.track, r.w, r.alone, solver.options().window_tolerance_s, fwd);
        if (!bad.empty()) cls = "wrong_optimal", message = bad;
      }
      ++t.classes[cls];
      ++t.by_mode[to_string(mode)][cls];
      if (!opt.answers_path.empty())
        t.answers.push_back({k, i, r.name, to_string(r.st.status), r.st.ok() ? r.st.energy : std::nan("")});
      if (cls == "optimal" || cls == "infeasible_on_bound") continue;
      ++t.failures_by_distance[distance_bucket(dist, on_bound)];
      Failure f;
      f.scenario = k, f.set = i, f.train = r.name, f.cls = cls, f.mode = to_string(mode);
      f.message = message, f.kind = l.kind, f.distance_s = dist;
      f.known = known_class(l, *s, f.train, cls, message);
      f.window_distance_s = window_bound_distance(l, *s, f.train, unimposed_signal(message));
      if (!f.known.empty()) ++t.known[f.known];
      std::ostringstream c;
      c << "# " << f.train << " " << cls << ": \"" << message << "\"\n# ttsep_random_windows --seed "
        << opt.seed << ": scenario " << k << ", window set " << i << " (" << f.mode
        << "), nearest bound " << number(dist) << " s" << (on_bound ? " (on it)" : "") << "\n# "
        << l.kind << "\n";
      f.toml = scenario_toml(l, *s, c.str());
      t.failures.push_back(std::move(f));
    }
  }
}

nlohmann::json summary_json(const Options& opt, const Tally& t) {
  nlohmann::json j;
  j["seed"] = opt.seed;
  j["first_scenario"] = opt.first_scenario;
  j["scenarios"] = opt.scenarios;
  j["sets_per_scenario"] = opt.sets;
  j["window_sets"] = t.sets;
  j["solves"] = t.solves;
  j["classes"] = t.classes;
  j["by_mode"] = t.by_mode;
  j["failures_by_bound_distance"] = t.failures_by_distance;
  j["failures"] = t.failures.size();
  j["failure_rate"] = t.solves ? static_cast<double>(t.failures.size()) / t.solves : 0.0;
  // Of the failures, those in the documented class, and those outside it (any optimal
  // answer that fails a check among them).
  long known = 0;
  for (const auto& [k, v] : t.known) known += v;
  j["known_class_failures"] = t.known;
  j["failures_outside_known_class"] = static_cast<long>(t.failures.size()) - known;
  j["forward_checks"] = t.forward_checks;
  j["redrawn_sets"] = t.redrawn;
  j["redrawn_lines"] = t.skipped_lines;
  j["skipped_sets"] = t.skipped_sets;
  j["seconds"] = t.seconds;
  return j;
}

std::string csv_field(const std::string& s) {
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{"Random two-train window sets for the inner solver (issue 13): every set inside the "
               "feasibility bounds must be solved"};
  app.add_option("--seed", opt.seed, "random seed");
  app.add_option("--scenarios", opt.scenarios, "random scenarios")->check(CLI::Range(1, 100000000));
  app.add_option("--first-scenario", opt.first_scenario,
                 "number of the first scenario (each is drawn from (seed, its number) alone: a "
                 "campaign's scenario K is rerun with --first-scenario K --scenarios 1)")
      ->check(CLI::Range(0, 100000000));
  app.add_option("--sets", opt.sets, "window sets per scenario")->check(CLI::Range(1, 100000000));
  app.add_option("--threads", opt.threads, "worker threads (0: all cores)")->check(CLI::Range(0, 1024));
  app.add_option("--forward-every", opt.forward_every,
                 "integrate every k-th optimal answer forward (0: never)")
      ->check(CLI::Range(0, 1000000000));
  app.add_option("--max-reproducers", opt.max_reproducers, "at most this many reproducer files")
      ->check(CLI::Range(0, 1000000000));
  app.add_option("--out-dir", opt.out_dir, "write a scenario TOML per failure here");
  app.add_option("--json", opt.json_path, "summary JSON file ('-': stdout)");
  app.add_option("--csv", opt.csv_path, "one CSV row per failure");
  app.add_option("--answers", opt.answers_path,
                 "one CSV row per solve: status and energy (to compare two builds)");
  app.add_flag("--allow-known", opt.allow_known,
               std::string("exit 0 when every failure is of the documented class ") + kKnownClass +
                   " (a follower not_converged whose earliest time within 1 ms of its latest-run"
                   " bound stalls with the final block a peak); any other failure still fails");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  int threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, opt.scenarios));

  const auto start = std::chrono::steady_clock::now();
  const SingleTrainSolver solver;
  std::atomic<int> next{0};
  std::vector<Tally> tallies(static_cast<size_t>(threads));
  std::vector<std::thread> pool;
  for (int w = 0; w < threads; ++w) {
    pool.emplace_back([&, w] {
      for (int k; (k = next.fetch_add(1)) < opt.scenarios;)
        run_scenario(opt, opt.first_scenario + k, solver, tallies[w]);
    });
  }
  for (auto& th : pool) th.join();
  Tally total;
  for (const auto& t : tallies) total.add(t);
  std::sort(total.failures.begin(), total.failures.end(), [](const Failure& a, const Failure& b) {
    return std::tie(a.scenario, a.set, a.train) < std::tie(b.scenario, b.set, b.train);
  });
  total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (!opt.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt.out_dir, ec);
    int written = 0;
    for (const auto& f : total.failures) {
      if (written >= opt.max_reproducers) break;
      const std::string path = opt.out_dir + "/" + f.cls + "-" + f.train + "-s" +
                               std::to_string(opt.seed) + "-" + std::to_string(f.scenario) + "-" +
                               std::to_string(f.set) + ".toml";
      std::ofstream out(path);
      out << f.toml;
      if (!out) {
        std::cerr << "ttsep_random_windows: error: --out-dir: cannot write " << path << "\n";
        return 2;
      }
      // The reproducer must be a valid scenario: parse it back as `ttsep solve` would.
      try {
        app::parse_scenario(f.toml, path);
      } catch (const std::exception& e) {
        std::cerr << "ttsep_random_windows: internal error: reproducer not a valid scenario: "
                  << e.what() << "\n";
        return 3;
      }
      ++written;
    }
  }
  if (!opt.csv_path.empty()) {
    std::ofstream out(opt.csv_path);
    out << "scenario,set,train,class,mode,bound_distance_s,window_bound_distance_s,known_class,"
           "kind,message\n";
    for (const auto& f : total.failures)
      out << f.scenario << "," << f.set << "," << f.train << "," << f.cls << "," << f.mode << ","
          << number(f.distance_s) << "," << number(f.window_distance_s) << "," << f.known << ","
          << csv_field(f.kind) << ","
          << csv_field(f.message) << "\n";
    if (!out) {
      std::cerr << "ttsep_random_windows: error: --csv: cannot write " << opt.csv_path << "\n";
      return 2;
    }
  }
  if (!opt.answers_path.empty()) {
    std::sort(total.answers.begin(), total.answers.end(), [](const auto& a, const auto& b) {
      return std::make_tuple(a.scenario, a.set, std::string(a.train)) <
             std::make_tuple(b.scenario, b.set, std::string(b.train));
    });
    std::ofstream out(opt.answers_path);
    out << "scenario,set,train,status,energy\n";
    char energy[32];
    for (const auto& a : total.answers) {
      std::snprintf(energy, sizeof energy, "%.17g", a.energy);
      out << a.scenario << "," << a.set << "," << a.train << "," << a.status << "," << energy << "\n";
    }
    if (!out) {
      std::cerr << "ttsep_random_windows: error: --answers: cannot write " << opt.answers_path << "\n";
      return 2;
    }
  }
  const std::string text = summary_json(opt, total).dump(2) + "\n";
  if (opt.json_path == "-") {
    std::cout << text;
  } else {
    std::ofstream out(opt.json_path);
    out << text;
    if (!out) {
      std::cerr << "ttsep_random_windows: error: --json: cannot write " << opt.json_path << "\n";
      return 2;
    }
  }
  long outside = static_cast<long>(total.failures.size());
  for (const auto& [k, v] : total.known) outside -= v;
  return (opt.allow_known ? outside == 0 : total.failures.empty()) ? 0 : 1;
}
