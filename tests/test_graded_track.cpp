// Tests of the exact solver on graded track (inner/graded_journey.cpp) against independent
// computations: the level engine with r0 shifted by a constant gradient, a forward ODE
// integration of the returned controls (Boost.Odeint), central differences of the energy in
// the journey time, and perturbed runs of the same journey time, which never cost less.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <limits>
#include <random>
#include <string>

#include "expect_close.hpp"
#include "forward_integration.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "inner/single_train_solver.hpp"
#ifdef TTSEP_GRADED_WITH_REFERENCE
#include <iostream>

#include "reference/reference_problem.hpp"
#endif

namespace ttsep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using testing::integrate_forward;

Train seed_train() { return Train{3.0, 0.3, 6.75e-3, 0.0, 5e-5}; }

// dJ/d(one time of the windows) by a central difference of step h_s; `failure` holds the
// solver's messages when either shifted solve fails.
struct EnergySlope {
  double slope = std::numeric_limits<double>::quiet_NaN();
  std::string failure;
};
EnergySlope energy_slope(const SingleTrainSolver& solver, const Train& train, const Track& track,
                         const TimeWindows& w, const std::function<double&(TimeWindows&)>& time,
                         double h_s) {
  TimeWindows wp = w, wm = w;
  time(wp) += h_s;
  time(wm) -= h_s;
  const Strategy sp = solver.solve(train, track, wp), sm = solver.solve(train, track, wm);
  EnergySlope d;
  if (!sp.ok() || !sm.ok()) d.failure = sp.message + " / " + sm.message;
  else d.slope = (sp.energy - sm.energy) / (2.0 * h_s);
  return d;
}

// dJ/dT of `st` (the solve at w) against a central difference of step h_s in the arrival time.
void expect_arrival_slope(const SingleTrainSolver& solver, const Train& train, const Track& track,
                          const TimeWindows& w, const Strategy& st, double h_s) {
  const EnergySlope d =
      energy_slope(solver, train, track, w, [](TimeWindows& v) -> double& { return v.arrive_s; }, h_s);
  ASSERT_TRUE(d.failure.empty()) << d.failure;
  EXPECT_CLOSE(st.d_energy_d_arrive, d.slope, 1e-6);
}

// Every phase within the limit where it starts, to round-off (each arc is monotone in speed on
// its segment, and one that crosses a limit change ends there).
void expect_limits_kept(const Track& track, const Strategy& st) {
  for (const Phase& ph : st.phases)
    EXPECT_LE(std::max(ph.v_start_mps, ph.v_end_mps), track.speed_limit_mps_at(ph.x_start_m) * (1.0 + 1e-12));
}

// The first braking hold (a hold of no traction energy) after the first phase that begins at or
// after x_m; -1 where there is none.
int braking_hold_from(const Strategy& st, double x_m) {
  for (int i = 1; i < static_cast<int>(st.phases.size()); ++i)
    if (st.phases[i].kind == PhaseKind::kHold && st.phases[i].energy == 0.0 && st.phases[i].x_start_m >= x_m)
      return i;
  return -1;
}

#ifdef TTSEP_GRADED_WITH_REFERENCE
// One train alone for the IPOPT transcription (reference/): every gradient, limit and train
// field the transcription knows, from x_0 at 0 s to x_n at arrive_s, no windows.
reference::ReferenceProblem reference_problem(const Train& train, const Track& track, double arrive_s) {
  reference::ReferenceProblem p;
  p.signals_m = track.signals_m;
  for (const GradientChange& g : track.gradients) p.gradient_permille.push_back({g.start_m, g.permille});
  for (const SpeedLimitChange& l : track.speed_limits) p.speed_limit_mps.push_back({l.start_m, l.limit_mps});
  reference::ReferenceTrain rt;
  rt.power_w_per_kg = train.power_w_per_kg;
  rt.brake_mps2 = train.brake_mps2;
  rt.r0_mps2 = train.r0_mps2;
  rt.r1_per_s = train.r1_per_s;
  rt.r2_per_m = train.r2_per_m;
  rt.force_limit_mps2 = train.force_limit_mps2;
  rt.max_speed_mps = train.max_speed_mps;
  rt.rotating_mass_factor = train.rotating_mass_factor;
  rt.arrive_s = arrive_s;
  p.trains = {rt};
  return p;
}

// The transcription's energy at each mesh (points per km), in order; empty after a failed solve
// (a test failure with the reference's report).
std::vector<double> reference_energies(const reference::ReferenceProblem& p,
                                       std::initializer_list<double> points_per_km) {
  EXPECT_EQ(p.validate(), "");
  if (!p.validate().empty()) return {};
  std::vector<double> e;
  for (double k : points_per_km) {
    reference::ReferenceOptions o;
    o.points_per_km = k;
    const reference::ReferenceSummary r = reference::solve_reference(p, o);
    EXPECT_TRUE(r.ok()) << r.short_report();
    if (!r.ok()) return {};
    e.push_back(r.total_energy);
  }
  return e;
}

// The exact energy against the transcription at K = 10 and 20 points per km: at or below the
// finer one (to round-off) and within the last mesh step, the meshes approaching from above.
void expect_within_reference_mesh(const Train& train, const Track& track, double arrive_s,
                                  double energy) {
  const std::vector<double> e = reference_energies(reference_problem(train, track, arrive_s), {10.0, 20.0});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_LT(e[1], e[0]);
  EXPECT_LE(energy, e[1] * (1.0 + 1e-9));
  EXPECT_LE(e[1] - energy, e[0] - e[1]) << energy << " " << e[1];
  std::cout << "  reference K = 10, 20: " << e[0] << ", " << e[1] << "\n";
}
#endif

// A 30 km line with signals every 6 km and rolling gradients: uphills, a mild downhill
// (a < r0) and downhills where r0 - a < 0 (a coast there has a positive equilibrium speed, up
// to 12.6 m/s on -1.5 per mille; the journeys' hold speeds are above it: non-steep).
Track rolling_line() {
  Track t;
  t.signals_m = {0.0, 6000.0, 12000.0, 18000.0, 24000.0, 30000.0};
  t.gradients = {{0.0, 2.0},      {2500.0, -0.5}, {7000.0, -1.5}, {9000.0, 4.0},
                 {13000.0, 0.0},  {15500.0, -1.2}, {21000.0, 1.5}, {26000.0, -1.0},
                 {28500.0, -1.5}};
  return t;
}

// Energy of the strategy and its signal times against the forward integration of its controls.
void expect_matches_forward(const Train& train, const Track& track, const TimeWindows& w,
                            const Strategy& st) {
  const auto f = integrate_forward(train, track, st, w.depart_s);
  ASSERT_TRUE(f.ok);
  // The ODE runs at 1e-13 tolerances over ~1e3 steps: 1e-8 relative is far above its error and
  // far below any wrong closed form or switching point (a 1 m error in a switching point moves
  // the stop by ~1 m, the energy by ~1e-4 relative).
  EXPECT_CLOSE(f.energy, st.energy, 1e-8);
  EXPECT_CLOSE(f.stop_position_m, track.signals_m.back(), 0.0, 1e-4);
  // The stop is a double root of e = v^2/2 in t (e ~ Q^2 (t_stop - t)^2 / 2), so the ODE's error
  // in e (~1e-13) moves the time it finds by ~sqrt(2e-13)/Q ~ 1e-6 s: 1e-4 s is that with room,
  // and far below a wrong switching point (1 m moves the arrival by ~0.05 s).
  EXPECT_CLOSE(f.stop_time_s, w.arrive_s, 0.0, 1e-4);
  for (int j = 1; j < track.n_sections(); ++j)
    EXPECT_CLOSE(f.signal_times_s[j], st.signal_times_s[j], 0.0, 1e-8) << "signal " << j;
}

// A constant gradient is level track with r0 - a: the graded path against the level engine.
TEST(GradedTrack, ConstantGradientIsLevelTrackWithShiftedResistance) {
  const SingleTrainSolver solver;
  for (double permille : {3.0, 0.5, -0.5}) {  // uphill, and downhills with r0 - a > 0
    Track graded{{0.0, 8000.0, 20000.0, 30000.0}};
    graded.gradients = {{0.0, permille}};
    const Train train = seed_train();
    Train shifted = train;
    shifted.r0_mps2 -= train.gradient_accel_mps2(permille);
    ASSERT_GE(shifted.r0_mps2, 0.0);
    const Track level{graded.signals_m};
    for (double T : {1400.0, 1800.0, 2600.0}) {
      const TimeWindows w = TimeWindows::unconstrained(3, 0.0, T);
      const Strategy g = solver.solve(train, graded, w);
      const Strategy l = solver.solve(shifted, level, w);
      ASSERT_TRUE(g.ok()) << g.message;
      ASSERT_TRUE(l.ok()) << l.message;
      // Two different engines to their residual tolerances (1e-12): 1e-10 leaves room for the
      // conditioning of the hold speed in the time.
      EXPECT_CLOSE(g.energy, l.energy, 1e-10) << permille << " per mille, T = " << T;
      EXPECT_CLOSE(g.hold_speeds_mps[0], l.hold_speeds_mps[0], 1e-10);
      EXPECT_CLOSE(g.brake_speed_mps, l.brake_speed_mps, 1e-9);
      EXPECT_CLOSE(g.d_energy_d_arrive, l.d_energy_d_arrive, 1e-9);
      for (int j = 1; j < 3; ++j) EXPECT_CLOSE(g.signal_times_s[j], l.signal_times_s[j], 1e-10);
    }
  }
}

TEST(GradedTrack, RollingLineMatchesForwardIntegration) {
  const SingleTrainSolver solver;
  const Track track = rolling_line();
  const Train train = seed_train();
  int solved = 0;
  for (double T : {1300.0, 1500.0, 1800.0, 2100.0}) {
    const TimeWindows w = TimeWindows::unconstrained(track.n_sections(), 100.0, 100.0 + T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << "T = " << T << ": " << st.message;
    ++solved;
    expect_matches_forward(train, track, w, st);
    // Gradients cut the arcs: more phases than power, hold, coast, brake.
    EXPECT_GT(st.phases.size(), 4u);
    EXPECT_STREQ(st.blocks.at(0).shape, "tangent");
  }
  EXPECT_EQ(solved, 4);
}

// Random trains and gradient profiles (including downhills with r0 - a < 0 and a coast or brake
// across several changes), forward-integrated.
void random_lines_match_forward_integration(double min_permille, double max_permille, int trials,
                                            int min_solved) {
  std::mt19937_64 rng(20261220);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const SingleTrainSolver solver;
  int solved = 0, refused = 0;
  for (int trial = 0; trial < trials; ++trial) {
    Train train = seed_train();
    train.power_w_per_kg = 1.0 + 3.0 * u(rng);
    train.r0_mps2 = 0.01 * u(rng);
    train.r1_per_s = u(rng) < 0.5 ? 0.0 : 1e-3 * u(rng);
    train.r2_per_m = 2e-5 + 6e-5 * u(rng);
    train.brake_mps2 = 0.2 + 0.5 * u(rng);
    if (u(rng) < 0.5) train.force_limit_mps2 = 0.25 + 0.5 * u(rng);  // P / F of 1.3-16 m/s
    Track track;
    const int n = 2 + static_cast<int>(4 * u(rng));
    track.signals_m = {0.0};
    for (int j = 0; j < n; ++j) track.signals_m.push_back(track.signals_m.back() + 2000.0 + 6000.0 * u(rng));
    const double X = track.signals_m.back();
    double x = 0.0;
    while (x < X) {
      track.gradients.push_back({x, min_permille + (max_permille - min_permille) * u(rng)});
      x += 300.0 + 3000.0 * u(rng);
    }
    // A journey of 1.05-1.6 times the fastest run (as the acceptance cases of issue 14).
    const FastestRun fr = fastest_run(PhaseIntegrals(train), track);
    if (!fr.ok()) continue;  // the train cannot drive this line at all
    const double T = fr.journey_time_s() * (1.05 + 0.55 * u(rng));
    (void)X;
    const TimeWindows w = TimeWindows::unconstrained(n, 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    if (st.status == SolveStatus::kInvalidInput) {
      // Refused by name: a steep section or a journey too short for a hold.
      EXPECT_TRUE(st.message.find("track.gradient") != std::string::npos ||
                  st.message.find("windows.arrive_s") != std::string::npos)
          << st.message;
      ++refused;
      continue;
    }
    ASSERT_TRUE(st.ok()) << "trial " << trial << ": " << st.message;
    ++solved;
    expect_matches_forward(train, track, w, st);
  }
  EXPECT_GE(solved, min_solved);
  ::testing::Test::RecordProperty("solved", solved);
  ::testing::Test::RecordProperty("refused", refused);
}

TEST(GradedTrack, RandomLinesMatchForwardIntegration) {
  random_lines_match_forward_integration(-2.0, 3.0, 60, 45);
}

// Steep sections: many holds interrupted by a coast or full power.
TEST(GradedTrack, RandomSteepLinesMatchForwardIntegration) {
  random_lines_match_forward_integration(-8.0, 12.0, 60, 15);
}


// dJ/d(arrival) = -mu and dJ/d(departure) = mu against central differences of J.
TEST(GradedTrack, SensitivitiesMatchCentralDifferences) {
  const SingleTrainSolver solver;
  const Track track = rolling_line();
  const Train train = seed_train();
  for (double T : {1400.0, 2200.0}) {
    const TimeWindows w = TimeWindows::unconstrained(track.n_sections(), 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    // h = 0.5 s: truncation h^2 |J'''| / 6 ~ 1e-9 J/kg/s, rounding 1e-12 J / h ~ 1e-8.
    const double h = 0.5;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, T), st, h);
    const Strategy late = solver.solve(train, track, TimeWindows::unconstrained(track.n_sections(), h, T));
    const Strategy early = solver.solve(train, track, TimeWindows::unconstrained(track.n_sections(), -h, T));
    ASSERT_TRUE(late.ok() && early.ok());
    EXPECT_CLOSE(st.d_energy_d_depart, (late.energy - early.energy) / (2.0 * h), 1e-6);
    EXPECT_LT(st.d_energy_d_arrive, 0.0);
  }
}

// Brute force: admissible runs of the same journey time, integrated forward (no closed form of
// the solver), never cost less than the solver's. A family is a change `perturb(phases, p)` of
// the strategy's controls by a parameter p; the final coast and brake points are then moved
// (Newton on difference quotients) so that the run still stops at x_n at the arrival time. The
// excesses are returned by p.
using Perturbation = std::function<void(std::vector<Phase>&, double)>;
std::map<double, double> excess_of_perturbed_runs(const Train& train, const Track& track,
                                                  const TimeWindows& w, const Strategy& st,
                                                  const Perturbation& perturb,
                                                  const std::vector<double>& params) {
  std::map<double, double> excess;
  int last_hold = -1, first_brake = -1;
  for (int i = 0; i < static_cast<int>(st.phases.size()); ++i) {
    if (st.phases[i].kind == PhaseKind::kHold) last_hold = i;
    if (st.phases[i].kind == PhaseKind::kBrake && first_brake < 0) first_brake = i;
  }
  EXPECT_GE(last_hold, 0);
  EXPECT_GT(first_brake, last_hold + 1);  // a coast between
  if (last_hold < 0 || first_brake <= last_hold + 1) return excess;
  auto length = [&](int i) { return st.phases[i].x_end_m - st.phases[i].x_start_m; };
  const double room = std::min({length(last_hold), length(last_hold + 1), length(first_brake - 1),
                                length(first_brake)});
  struct Outcome {
    double stop_m, time_s, energy;
  };
  auto run = [&](double p_value, double d_coast, double d_brake) {
    Strategy p = st;
    perturb(p.phases, p_value);
    p.phases[last_hold].x_end_m += d_coast;
    p.phases[last_hold + 1].x_start_m += d_coast;
    p.phases[first_brake - 1].x_end_m += d_brake;
    p.phases[first_brake].x_start_m += d_brake;
    const auto f = integrate_forward(train, track, p, w.depart_s);
    EXPECT_TRUE(f.ok);
    return Outcome{f.stop_position_m, f.stop_time_s, f.energy};
  };
  EXPECT_CLOSE(run(0.0, 0.0, 0.0).energy, st.energy, 1e-8);
  for (double pv : params) {
    double dc = 0.0, db = 0.0;
    Outcome o = run(pv, dc, db);
    for (int it = 0; it < 20; ++it) {
      const double r0 = o.stop_m - track.signals_m.back(), r1 = o.time_s - w.arrive_s;
      if (std::abs(r0) < 1e-6 && std::abs(r1) < 1e-6) break;
      const double h = 0.5;
      const Outcome oc = run(pv, dc + h, db), ob = run(pv, dc, db + h);
      const double j00 = (oc.stop_m - o.stop_m) / h, j01 = (ob.stop_m - o.stop_m) / h;
      const double j10 = (oc.time_s - o.time_s) / h, j11 = (ob.time_s - o.time_s) / h;
      const double det = j00 * j11 - j01 * j10;
      dc -= (j11 * r0 - j01 * r1) / det;
      db -= (-j10 * r0 + j00 * r1) / det;
      if (!(std::max(std::abs(dc), std::abs(db)) < room)) break;
      o = run(pv, dc, db);
    }
    EXPECT_LT(std::abs(o.stop_m - track.signals_m.back()), 1e-6) << "p = " << pv;
    EXPECT_LT(std::abs(o.time_s - w.arrive_s), 1e-6) << "p = " << pv;
    excess[pv] = o.energy - st.energy;
    // The ODE's error (1e-8 relative, see expect_matches_forward) bounds what counts as equal.
    EXPECT_GT(o.energy, st.energy * (1.0 - 1e-8)) << "p = " << pv;
  }
  return excess;
}

// Another hold power (holding V' = V + dv on every segment, the speed relaxing to V' from the
// power's end): a wrong costate jump at a gradient change would put the brake point, and so
// the optimum of this family, elsewhere.
TEST(GradedTrack, PerturbedRunsOfTheSameTimeNeverCostLess) {
  const SingleTrainSolver solver;
  const Track track = rolling_line();
  const Train train = seed_train();
  const TimeWindows w = TimeWindows::unconstrained(track.n_sections(), 0.0, 1500.0);
  const Strategy st = solver.solve(train, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  int last_hold = -1, first_brake = -1;
  for (int i = 0; i < static_cast<int>(st.phases.size()); ++i) {
    if (st.phases[i].kind == PhaseKind::kHold) last_hold = i;
    if (st.phases[i].kind == PhaseKind::kBrake && first_brake < 0) first_brake = i;
  }
  ASSERT_GT(first_brake, last_hold + 1);
  // The coast crosses a gradient change (a costate jump).
  EXPECT_NE(track.permille_at(st.phases[last_hold + 1].x_start_m),
            track.permille_at(st.phases[first_brake - 1].x_start_m));
  const double V = st.hold_speeds_mps[0];
  auto hold_at = [V](std::vector<Phase>& phases, double dv) {
    for (Phase& ph : phases)
      if (ph.kind == PhaseKind::kHold) ph.v_start_mps = ph.v_end_mps = V + dv;
  };
  auto excess = excess_of_perturbed_runs(train, track, w, st, hold_at,
                                         {-0.2, -0.05, -0.015, 0.015, 0.05, 0.2});
  // The family's energy grows quadratically away from V: the check can see a displaced optimum.
  for (double dv : {-0.2, -0.05, 0.05, 0.2}) EXPECT_GT(excess[dv], 1e-6 * st.energy) << dv;
  // Symmetric to first order: the family's minimum lies within 0.1 * 0.015 m/s of V (a slope of
  // the excess at V would show as an asymmetry of its two sides).
  const double a = excess[-0.015], b = excess[0.015];
  EXPECT_LT(std::abs(a - b), 0.1 * (a + b)) << a << " vs " << b;
}

// A steep uphill (25 per mille: full power holds only ~11.8 m/s) and a steep downhill (-6 per
// mille: coasting accelerates below ~32 m/s) inside the line: the hold is interrupted by full
// power, or a coast, that starts before the steep section and ends where the speed is V again
// with alpha = V.
Track steep_line(double permille, double start_m = 4000.0) {
  Track t{{0.0, 10000.0, 20000.0}};
  t.gradients = {{0.0, 0.0}, {start_m, permille}, {start_m + 2000.0, 0.0}};
  return t;
}

TEST(GradedTrack, SteepSectionsInterruptTheHold) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  struct Case {
    double permille, T;
    PhaseKind interruption;
    double start_m = 4000.0;
  };
  // The last case: the downhill begins at 300 m, so the power from rest switches straight to
  // the coast (alpha = v there, no hold before the downhill).
  for (const Case& c : {Case{25.0, 1000.0, PhaseKind::kPower}, Case{25.0, 1300.0, PhaseKind::kPower},
                        Case{-6.0, 1000.0, PhaseKind::kCoast}, Case{-6.0, 3000.0, PhaseKind::kCoast},
                        Case{-6.0, 1000.0, PhaseKind::kCoast, 300.0}}) {
    const Track track = steep_line(c.permille, c.start_m);
    const TimeWindows w = TimeWindows::unconstrained(2, 0.0, c.T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << c.permille << " per mille, T = " << c.T << ": " << st.message;
    expect_matches_forward(train, track, w, st);
    // hold, interruption starting before x = 4000, hold again after x = 6000.
    int start = -1, resume = -1;
    const PhaseKind before = c.start_m < 1000.0 ? PhaseKind::kPower : PhaseKind::kHold;
    for (int i = 1; i + 1 < static_cast<int>(st.phases.size()); ++i) {
      if (st.phases[i - 1].kind == before && st.phases[i].kind == c.interruption && start < 0)
        start = i;
      if (start >= 0 && resume < 0 && i > start && st.phases[i].kind == PhaseKind::kHold) resume = i;
    }
    ASSERT_GE(start, 0) << c.permille << " " << c.T;
    ASSERT_GT(resume, start);
    if (before == PhaseKind::kHold) {
      EXPECT_LT(st.phases[start].x_start_m, c.start_m);
    }
    EXPECT_GT(st.phases[resume].x_start_m, c.start_m + 2000.0);
    const double V = st.hold_speeds_mps[0];
    EXPECT_CLOSE(st.phases[resume].v_start_mps, V, 1e-12);

    // dJ/dT against a central difference.
    const double h = 0.5;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(2, 0.0, c.T), st, h);

    // Brute force: the interruption started earlier or later (its controls unchanged, the hold
    // after it relaxing back to V) costs more, symmetrically to first order.
    auto shift_start = [start](std::vector<Phase>& phases, double dx) {
      phases[start - 1].x_end_m += dx;
      phases[start].x_start_m += dx;
    };
    const double room = std::min(st.phases[start - 1].x_end_m - st.phases[start - 1].x_start_m,
                                 st.phases[start].x_end_m - st.phases[start].x_start_m);
    const double d = std::min({20.0, 0.5 * room, 0.5 * V});  // compensable by the final coast
    auto excess = excess_of_perturbed_runs(train, track, w, st, shift_start, {-d, -0.25 * d, 0.25 * d, d});
    EXPECT_GT(excess[-d], 1e-7 * st.energy) << c.permille << " " << c.T;
    EXPECT_GT(excess[d], 1e-7 * st.energy) << c.permille << " " << c.T;
    const double a = excess[-0.25 * d], b = excess[0.25 * d];
    EXPECT_LT(std::abs(a - b), 0.2 * (a + b)) << c.permille << " " << c.T << ": " << a << " vs " << b;
  }
}

// A steep downhill to the end of the line: the final coast begins before it, crosses it
// (faster, then slower) and brakes where its line reaches zero; the hold never resumes. The
// same where the downhill ends 1 km before x_n: the coast after it is still above V at x_n.
TEST(GradedTrack, FinalCoastAcrossASteepDownhill) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  for (double downhill_end_m : {20000.0, 19000.0})
  for (double T : {1000.0, 1400.0}) {
    SCOPED_TRACE("downhill to " + std::to_string(downhill_end_m) + " m");
    Track track{{0.0, 10000.0, 20000.0}};
    track.gradients = {{0.0, 0.0}, {16000.0, -6.0}};
    if (downhill_end_m < 20000.0) track.gradients.push_back({downhill_end_m, 0.0});
    const TimeWindows w = TimeWindows::unconstrained(2, 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << "T = " << T << ": " << st.message;
    expect_matches_forward(train, track, w, st);
    double last_hold_end = 0.0;
    bool speeds_up = false;  // the downhill speeds the coast up
    for (const Phase& ph : st.phases) {
      if (ph.kind == PhaseKind::kHold) last_hold_end = ph.x_end_m;
      if (ph.kind == PhaseKind::kCoast && ph.v_end_mps > ph.v_start_mps) speeds_up = true;
    }
    EXPECT_LT(last_hold_end, 16000.0);
    EXPECT_TRUE(speeds_up);
    const double h = 0.5;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(2, 0.0, T), st, h);
    const double V = st.hold_speeds_mps[0];
    auto hold_at = [V](std::vector<Phase>& phases, double dv) {
      for (Phase& ph : phases)
        if (ph.kind == PhaseKind::kHold) ph.v_start_mps = ph.v_end_mps = V + dv;
    };
    auto excess = excess_of_perturbed_runs(train, track, w, st, hold_at, {-0.1, -0.02, 0.02, 0.1});
    EXPECT_GT(excess[-0.1], 1e-7 * st.energy) << T;
    EXPECT_GT(excess[0.1], 1e-7 * st.energy) << T;
    const double a = excess[-0.02], b = excess[0.02];
    EXPECT_LT(std::abs(a - b), 0.2 * (a + b)) << T << ": " << a << " vs " << b;
  }
}

// Two steep downhills (-6 per mille, 1500 m each) with a short gap between them where the
// coast from the first is still above V when the second begins: one coast from before the
// first crosses both (alpha and lambda carried across the four changes, the speed above V on
// the gap) and the hold resumes after the second with alpha = V. With a longer gap the speed
// returns to V between them, but the second stretch's coast would have to begin before that:
// again one coast across both, which dips below V on the gap.
Track two_steep_downhills(double gap_m) {
  Track t{{0.0, 10000.0, 20000.0}};
  t.gradients = {{0.0, 0.0}, {4000.0, -6.0}, {5500.0, 0.0}, {5500.0 + gap_m, -6.0},
                 {7000.0 + gap_m, 0.0}};
  return t;
}

TEST(GradedTrack, OneCoastAcrossTwoSteepDownhills) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  struct Case {
    double gap_m, T;
  };
  // Gap 1500 m at T = 1000 s: the hold resumes between the two (two interruptions, as in
  // SteepSectionsInterruptTheHold); every other case is one coast across both.
  for (const Case& c : {Case{100.0, 1000.0}, Case{100.0, 1300.0}, Case{300.0, 1000.0},
                        Case{300.0, 1300.0}, Case{800.0, 1000.0}, Case{800.0, 1300.0},
                        Case{1500.0, 1300.0}}) {
    SCOPED_TRACE("gap " + std::to_string(c.gap_m) + " m, T = " + std::to_string(c.T) + " s");
    const Track track = two_steep_downhills(c.gap_m);
    const double end_m = 7000.0 + c.gap_m;
    const TimeWindows w = TimeWindows::unconstrained(2, 0.0, c.T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_matches_forward(train, track, w, st);
    const double V = st.hold_speeds_mps[0];
    // hold, one coast from before x = 4000 to beyond the second stretch, hold again at V.
    int start = -1, resume = -1;
    for (int i = 1; i + 1 < static_cast<int>(st.phases.size()); ++i) {
      if (start < 0 && st.phases[i - 1].kind == PhaseKind::kHold && st.phases[i].kind == PhaseKind::kCoast)
        start = i;
      if (start >= 0 && resume < 0 && st.phases[i].kind == PhaseKind::kHold) resume = i;
    }
    ASSERT_GE(start, 0);
    ASSERT_GT(resume, start);
    EXPECT_LT(st.phases[start].x_start_m, 4000.0);
    EXPECT_GT(st.phases[resume].x_start_m, end_m);
    for (int i = start; i < resume; ++i) EXPECT_EQ(st.phases[i].kind, PhaseKind::kCoast) << i;
    EXPECT_CLOSE(st.phases[resume].v_start_mps, V, 1e-12);

    // dJ/dT against a central difference.
    const double h = 0.5;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(2, 0.0, c.T), st, h);

    // Brute force: the coast started earlier or later (the hold after it relaxing back to V)
    // costs more, symmetrically to first order: its start is where alpha = V after the second
    // stretch, not after the first.
    auto shift_start = [start](std::vector<Phase>& phases, double dx) {
      phases[start - 1].x_end_m += dx;
      phases[start].x_start_m += dx;
    };
    const double room = std::min(st.phases[start - 1].x_end_m - st.phases[start - 1].x_start_m,
                                 st.phases[start].x_end_m - st.phases[start].x_start_m);
    // d is 0.5 V here (~12 m), so the excess at d / 4 (~2e-5 J/kg) is within a few times the
    // ODE's noise (1e-8 relative, ~5e-6 J/kg); the symmetry is checked at d / 2 (~9e-5 J/kg).
    const double d = std::min({20.0, 0.5 * room, 0.5 * V});
    auto excess = excess_of_perturbed_runs(train, track, w, st, shift_start, {-d, -0.5 * d, 0.5 * d, d});
    EXPECT_GT(excess[-d], 1e-7 * st.energy);
    EXPECT_GT(excess[d], 1e-7 * st.energy);
    const double a = excess[-0.5 * d], b = excess[0.5 * d];
    EXPECT_LT(std::abs(a - b), 0.2 * (a + b)) << a << " vs " << b;
  }
}

#ifdef TTSEP_GRADED_WITH_REFERENCE
// The same shape against the IPOPT transcription (reference/): its energy approaches the exact
// one as the mesh doubles, from above, within its last mesh step.
TEST(GradedTrack, OneCoastAcrossTwoSteepDownhillsMatchesTheReference) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  const Track track = two_steep_downhills(300.0);
  const double T = 1000.0;
  const Strategy exact = solver.solve(train, track, TimeWindows::unconstrained(2, 0.0, T));
  ASSERT_TRUE(exact.ok()) << exact.message;
  const reference::ReferenceProblem p = reference_problem(train, track, T);
  const std::vector<double> e = reference_energies(p, {5.0, 10.0, 20.0});
  ASSERT_FALSE(e.empty());
  EXPECT_LT(std::abs(e[1] - exact.energy), std::abs(e[0] - exact.energy));
  EXPECT_LT(std::abs(e[2] - exact.energy), std::abs(e[1] - exact.energy));
  EXPECT_LE(exact.energy, e[2] * (1.0 + 1e-9));  // at or below the transcription
  EXPECT_LE(std::abs(e[2] - exact.energy), std::abs(e[2] - e[1])) << exact.energy << " " << e[2];
  std::cout << "one coast across two steep downhills: exact " << exact.energy
            << ", reference K = 5, 10, 20: " << e[0] << ", " << e[1] << ", " << e[2] << "\n";
}
#endif

// A force limit (p <= min(P, F v)): the power from rest runs at the force limit up to P / F,
// then at full power; checked on rolling lines, with steep sections, against forward
// integration, central differences and other hold powers.
TEST(GradedTrack, ForceLimitedStart) {
  const SingleTrainSolver solver;
  Train train = seed_train();
  train.force_limit_mps2 = 0.3;  // P / F = 10 m/s
  const Strategy level_unlimited =
      solver.solve(seed_train(), Track{rolling_line().signals_m},
                   TimeWindows::unconstrained(rolling_line().n_sections(), 0.0, 1500.0));
  struct Case {
    Track track;
    double T;
  };
  for (const Case& c : {Case{rolling_line(), 1500.0}, Case{rolling_line(), 2000.0},
                        Case{Track{rolling_line().signals_m}, 1500.0},
                        Case{steep_line(25.0), 1300.0}, Case{steep_line(-6.0, 300.0), 1000.0}}) {
    const TimeWindows w = TimeWindows::unconstrained(c.track.n_sections(), 0.0, c.T);
    const Strategy st = solver.solve(train, c.track, w);
    ASSERT_TRUE(st.ok()) << "T = " << c.T << ": " << st.message;
    expect_matches_forward(train, c.track, w, st);
    // The first power arc ends at P / F (or at the hold speed below it).
    ASSERT_FALSE(st.phases.empty());
    EXPECT_LE(st.phases[0].v_end_mps, 10.0 + 1e-9);
    const double h = 0.5;
    expect_arrival_slope(solver, train, c.track, TimeWindows::unconstrained(c.track.n_sections(), 0.0, c.T), st, h);
    const double V = st.hold_speeds_mps[0];
    auto hold_at = [V](std::vector<Phase>& phases, double dv) {
      for (Phase& ph : phases)
        if (ph.kind == PhaseKind::kHold) ph.v_start_mps = ph.v_end_mps = V + dv;
    };
    auto excess = excess_of_perturbed_runs(train, c.track, w, st, hold_at, {-0.05, -0.01, 0.01, 0.05});
    EXPECT_GT(excess[-0.05], 1e-8 * st.energy);
    EXPECT_GT(excess[0.05], 1e-8 * st.energy);
    const double a = excess[-0.01], b = excess[0.01];
    EXPECT_LT(std::abs(a - b), 0.2 * (a + b)) << a << " vs " << b;
  }
  // The force limit costs time at the start, so the same journey needs more energy.
  const Strategy level_forced = solver.solve(train, Track{rolling_line().signals_m},
                                             TimeWindows::unconstrained(rolling_line().n_sections(), 0.0, 1500.0));
  ASSERT_TRUE(level_forced.ok() && level_unlimited.ok());
  EXPECT_GT(level_forced.energy, level_unlimited.energy);
}

// A binding window on a line with a steep stretch (25 per mille up, -6 per mille down, 2 km)
// in a pinned block: block 0 (the stretch at 4-6 km, the pin at 10 km), the stretch across the
// pin (9-11 km: the junction's arc crosses it), and the final block (14-16 km). The block's
// hold at its own V_b is interrupted as the unpinned hold is (a coast or full power from the
// hold back to V_b with alpha = V_b). Checked: the controls forward-integrated, the pinned
// signal at its bound, the multiplier and dJ/dt_n against central differences, each block's
// mu = psi(V_b) and the multiplier mu+ - mu-, and the interruption in the block it belongs to.
struct SteepPinCase {
  double permille, start_m, shift_s, T;
  bool latest;
};

std::vector<SteepPinCase> steep_pin_cases() {
  std::vector<SteepPinCase> cases;
  for (double permille : {25.0, -6.0})
    for (double shift : {10.0, 30.0})
      for (bool latest : {true, false})
        for (double T : {1000.0, 1300.0}) {
          if (permille == 25.0 && shift == 30.0 && latest && T == 1000.0) continue;  // infeasible
          cases.push_back({permille, 4000.0, shift, T, latest});
        }
  // The stretch across the pin (the junction crosses it), and in the final block.
  for (const SteepPinCase& c : {SteepPinCase{25.0, 9000.0, 10.0, 1000.0, true},
                                SteepPinCase{25.0, 9000.0, 30.0, 1000.0, true},
                                SteepPinCase{25.0, 9000.0, 10.0, 1300.0, false},
                                SteepPinCase{25.0, 9000.0, 30.0, 1300.0, false},
                                SteepPinCase{-6.0, 9000.0, 10.0, 1000.0, true},
                                SteepPinCase{-6.0, 9000.0, 30.0, 1300.0, true},
                                SteepPinCase{-6.0, 9000.0, 10.0, 1300.0, false},
                                SteepPinCase{-6.0, 14000.0, 2.0, 1000.0, false},
                                // The final block without a hold: the coast from before the pin
                                // crosses the downhill into the final brake.
                                SteepPinCase{-6.0, 14000.0, 10.0, 1300.0, true},
                                SteepPinCase{-6.0, 14000.0, 30.0, 1300.0, true}})
    cases.push_back(c);
  return cases;
}

TimeWindows steep_pin_windows(const Strategy& alone, const SteepPinCase& c) {
  TimeWindows w = TimeWindows::unconstrained(2, 0.0, c.T);
  (c.latest ? w.latest_s : w.earliest_s)[1] = alone.signal_times_s[1] + (c.latest ? -c.shift_s : c.shift_s);
  return w;
}

TEST(GradedTrack, SteepStretchInAPinnedBlock) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  for (const SteepPinCase& c : steep_pin_cases()) {
    SCOPED_TRACE(std::to_string(c.permille) + " per mille from " + std::to_string(c.start_m) + " m, " +
                 (c.latest ? "latest" : "earliest") + " shifted " + std::to_string(c.shift_s) + " s, T = " +
                 std::to_string(c.T) + " s");
    const Track track = steep_line(c.permille, c.start_m);
    const Strategy alone = solver.solve(train, track, TimeWindows::unconstrained(2, 0.0, c.T));
    ASSERT_TRUE(alone.ok()) << alone.message;
    const TimeWindows w = steep_pin_windows(alone, c);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    ASSERT_EQ(st.blocks.size(), 2u);
    EXPECT_GT(st.energy, alone.energy);
    expect_matches_forward(train, track, w, st);
    const double bound = c.latest ? w.latest_s[1] : w.earliest_s[1];
    EXPECT_CLOSE(st.signal_times_s[1], bound, 0.0, 1e-7);
    // Tangent blocks: mu_b = psi(V_b) where the block holds, the multiplier their difference,
    // of the bound's sign. The final block without a hold: only in the last two cases.
    for (const Block& b : st.blocks) {
      if (b.has_hold) {
        EXPECT_CLOSE(b.mu, train.psi(b.hold_speed_mps), 1e-12);
      }
    }
    EXPECT_EQ(st.blocks[1].has_hold, !(c.start_m == 14000.0 && c.T == 1300.0));
    const double mult = (c.latest ? st.d_energy_d_latest : st.d_energy_d_earliest)[1];
    EXPECT_CLOSE(mult, st.blocks[1].mu - st.blocks[0].mu, 1e-12);
    EXPECT_TRUE(c.latest ? mult < 0.0 : mult > 0.0) << mult;
    EXPECT_CLOSE(st.d_energy_d_arrive, -st.blocks[1].mu, 1e-12);
    // The steep stretch is not held: an interruption (or the junction) crosses it, and where it
    // lies inside a block, the hold resumes after it at that block's V_b.
    const double s0 = c.start_m, s1 = c.start_m + 2000.0;
    for (const Phase& ph : st.phases)
      if (ph.kind == PhaseKind::kHold) {
        EXPECT_TRUE(ph.x_end_m <= s0 || ph.x_start_m >= s1) << ph.x_start_m;
      }
    if (s1 < 10000.0 || s0 > 10000.0) {
      const int b = s1 < 10000.0 ? 0 : 1;
      bool resumed = false;
      for (size_t i = 1; i < st.phases.size(); ++i)
        if (st.phases[i].kind == PhaseKind::kHold && st.phases[i - 1].kind != PhaseKind::kHold &&
            st.phases[i].x_start_m >= s1 && st.phases[i].x_start_m < (b == 0 ? 10000.0 : 20000.0)) {
          resumed = true;
          EXPECT_CLOSE(st.phases[i].v_start_mps, st.blocks[b].hold_speed_mps, 1e-12);
          EXPECT_EQ(st.phases[i - 1].kind, c.permille > 0.0 ? PhaseKind::kPower : PhaseKind::kCoast);
        }
      EXPECT_TRUE(resumed || b == 1);  // in the final block the final coast may cross it
    }
    // Central differences (h = 0.01 s, as in BindingWindowsOnRollingLine...).
    const double h = 0.01;
    const EnergySlope at_pin = energy_slope(
        solver, train, track, w, [&](TimeWindows& v) -> double& { return (c.latest ? v.latest_s : v.earliest_s)[1]; }, h);
    ASSERT_TRUE(at_pin.failure.empty()) << at_pin.failure;
    EXPECT_CLOSE(at_pin.slope, mult, 1e-6);
    const EnergySlope at_arrival =
        energy_slope(solver, train, track, w, [](TimeWindows& v) -> double& { return v.arrive_s; }, h);
    ASSERT_TRUE(at_arrival.failure.empty()) << at_arrival.failure;
    EXPECT_CLOSE(at_arrival.slope, st.d_energy_d_arrive, 1e-6);
  }
}

#ifdef TTSEP_GRADED_WITH_REFERENCE
// The same runs against the IPOPT transcription with the same windows (reference/): ttsep's
// energy at or below the reference's, within its mesh error (the difference of two meshes).
TEST(GradedTrack, SteepStretchInAPinnedBlockMatchesTheReference) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  int compared = 0;
  for (const SteepPinCase& c : steep_pin_cases()) {
    // One of each shape (the last: the final block without a hold).
    const bool no_hold = c.start_m == 14000.0 && c.T == 1300.0 && c.shift_s == 10.0;
    if (!no_hold && (c.T != 1000.0 || (c.shift_s != 10.0 && c.start_m != 14000.0))) continue;
    SCOPED_TRACE(std::to_string(c.permille) + " per mille from " + std::to_string(c.start_m) + " m, " +
                 (c.latest ? "latest" : "earliest"));
    const Track track = steep_line(c.permille, c.start_m);
    const Strategy alone = solver.solve(train, track, TimeWindows::unconstrained(2, 0.0, c.T));
    ASSERT_TRUE(alone.ok()) << alone.message;
    const TimeWindows w = steep_pin_windows(alone, c);
    const Strategy exact = solver.solve(train, track, w);
    ASSERT_TRUE(exact.ok()) << exact.message;
    reference::ReferenceProblem p = reference_problem(train, track, c.T);
    reference::ReferenceTrain& rt = p.trains[0];
    rt.earliest_s.assign(3, -kInf);
    rt.latest_s.assign(3, kInf);
    (c.latest ? rt.latest_s : rt.earliest_s)[1] = c.latest ? w.latest_s[1] : w.earliest_s[1];
    const std::vector<double> e = reference_energies(p, {10.0, 20.0});
    ASSERT_FALSE(e.empty());
    EXPECT_LE(exact.energy, e[1] * (1.0 + 1e-9)) << exact.energy << " " << e[1];
    EXPECT_LE(e[1] - exact.energy, std::abs(e[0] - e[1])) << exact.energy << " " << e[0] << " " << e[1];
    std::cout << c.permille << " per mille from " << c.start_m << " m, " << (c.latest ? "latest" : "earliest")
              << ": exact " << exact.energy << ", reference K = 10, 20: " << e[0] << ", " << e[1] << "\n";
    ++compared;
  }
  EXPECT_EQ(compared, 8);
}
#endif

// A final block without a hold on a constant gradient (the pin 6 km before x_n, 30 s from the
// run alone's time): the graded path's "pure" (latest) and "peak" (earliest) final blocks against
// the level engine's with r0 - a, on an uphill and a downhill.
TEST(GradedTrack, FinalBlockWithoutAHoldIsLevelTrackWithShiftedResistance) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  int compared = 0, without_hold = 0;
  for (double permille : {3.0, -0.5}) {
    Track graded{{0.0, 6000.0, 12000.0, 18000.0, 24000.0, 30000.0}};
    graded.gradients = {{0.0, permille}};
    Train shifted = train;
    shifted.r0_mps2 -= train.gradient_accel_mps2(permille);
    const Track level{graded.signals_m};
    const TimeWindows free = TimeWindows::unconstrained(5, 0.0, 1800.0);
    const Strategy alone = solver.solve(train, graded, free);
    ASSERT_TRUE(alone.ok()) << alone.message;
    for (bool latest : {true, false}) {
      TimeWindows w = free;
      if (latest) w.latest_s[4] = alone.signal_times_s[4] - 30.0;
      else w.earliest_s[4] = alone.signal_times_s[4] + 30.0;
      const Strategy g = solver.solve(train, graded, w), l = solver.solve(shifted, level, w);
      ASSERT_TRUE(l.ok()) << l.message;
      ASSERT_TRUE(g.ok()) << permille << " latest " << latest << ": " << g.message;
      ASSERT_EQ(g.blocks.size(), 2u);
      ASSERT_EQ(l.blocks.size(), 2u);
      EXPECT_EQ(g.blocks[1].has_hold, l.blocks[1].has_hold);
      EXPECT_STREQ(g.blocks[1].shape, l.blocks[1].shape);
      without_hold += !l.blocks[1].has_hold;
      EXPECT_CLOSE(g.energy, l.energy, 1e-10) << permille << " latest " << latest;
      for (int b = 0; b < 2; ++b) {
        EXPECT_CLOSE(g.blocks[b].mu, l.blocks[b].mu, 1e-8) << b;
        EXPECT_CLOSE(g.blocks[b].lambda, l.blocks[b].lambda, 1e-8) << b;
        EXPECT_CLOSE(g.blocks[b].hold_speed_mps, l.blocks[b].hold_speed_mps, 1e-9) << b;
      }
      const auto& gm = latest ? g.d_energy_d_latest : g.d_energy_d_earliest;
      const auto& lm = latest ? l.d_energy_d_latest : l.d_energy_d_earliest;
      EXPECT_CLOSE(gm[4], lm[4], 1e-8);
      EXPECT_CLOSE(g.d_energy_d_arrive, l.d_energy_d_arrive, 1e-8);
      for (int k = 1; k < 5; ++k) EXPECT_CLOSE(g.signal_times_s[k], l.signal_times_s[k], 1e-10);
      expect_matches_forward(train, graded, w, g);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 4);
  EXPECT_EQ(without_hold, 2);
}

// ---- Binding windows on a line with a speed limit (issue 14, two trains on real lines) ----

Train ttobench_virm6();                      // below, with the tests of binding speed limits
Track ttobench_speed_limit_line(double w_kmh);

// A window that binds on TTOBench's 120 km/h line (VIRM6; the zone [25, 35) km, signals every
// 2 km), where a block's hold speed is above the limit (the two-train case of results/bench/
// real-lines-optimize.md: the leader's latest time at 30 km inside the zone, the follower's hold
// after its earliest time at 24 km above the limit at the search's start). Three shapes: the zone
// wholly inside block 0 (before the pin) or block 1 (after it), held as the unpinned run holds it
// (coast, brake, to W at 25 km, hold W, full power back to the block's V_b); and the zone through
// the pin (a latest time inside it): block 0 approaches and holds W and the junction leaves the
// hold at W by a coast (alpha = W) through the pin down to V_1 < W.
struct CapPinCase {
  double T;
  int signal;
  bool latest;
  double shift_s;
  int cap_block;  // the block whose hold is at W on the zone (-1: through the pin)
};

std::vector<CapPinCase> cap_pin_cases() {
  return {{1600.0, 12, false, 5.0, 1},  {1600.0, 12, false, 10.0, 1}, {1600.0, 18, true, 5.0, 0},
          {1600.0, 20, true, 20.0, 0},  {1600.0, 15, true, 20.0, -1}, {1669.0, 15, true, 60.0, -1},
          {1600.0, 13, true, 20.0, -1}, {1669.0, 17, true, 60.0, -1}};
}

TimeWindows cap_pin_windows(const Track& track, const Strategy& alone, const CapPinCase& c) {
  TimeWindows w = TimeWindows::unconstrained(track.n_sections(), 0.0, c.T);
  (c.latest ? w.latest_s : w.earliest_s)[c.signal] =
      alone.signal_times_s[c.signal] + (c.latest ? -c.shift_s : c.shift_s);
  return w;
}

TEST(GradedTrack, BindingWindowOnALineWithASpeedLimit) {
  const SingleTrainSolver solver;
  const Train train = ttobench_virm6();
  const Track track = ttobench_speed_limit_line(120.0);
  const double W = 120.0 / 3.6, x1 = 25000.0, x2 = 35000.0;
  for (const CapPinCase& c : cap_pin_cases()) {
    SCOPED_TRACE("T = " + std::to_string(c.T) + ", " + (c.latest ? "latest" : "earliest") + " at signal " +
                 std::to_string(c.signal) + " shifted " + std::to_string(c.shift_s) + " s");
    const Strategy alone = solver.solve(train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, c.T));
    ASSERT_TRUE(alone.ok()) << alone.message;
    const TimeWindows w = cap_pin_windows(track, alone, c);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    ASSERT_EQ(st.blocks.size(), 2u);
    EXPECT_GT(st.energy, alone.energy);
    expect_matches_forward(train, track, w, st);
    const double x_pin = track.signals_m[c.signal];
    const double bound = c.latest ? w.latest_s[c.signal] : w.earliest_s[c.signal];
    EXPECT_CLOSE(st.signal_times_s[c.signal], bound, 0.0, 1e-7);
    const double V0 = st.blocks[0].hold_speed_mps, V1 = st.blocks[1].hold_speed_mps;
    for (const Block& b : st.blocks) {
      if (b.has_hold) {
        EXPECT_CLOSE(b.mu, train.psi(b.hold_speed_mps), 1e-12);
      }
    }
    // Every limit kept; the zone held at W from its start, where the block's V_b is above W.
    for (const Phase& ph : st.phases)
      EXPECT_LE(std::max(ph.v_start_mps, ph.v_end_mps),
                std::min(train.max_speed_mps, track.speed_limit_mps_at(ph.x_start_m)) * (1.0 + 1e-12))
          << ph.x_start_m;
    int first = -1, last = -1;
    for (int i = 0; i < static_cast<int>(st.phases.size()); ++i)
      if (st.phases[i].kind == PhaseKind::kHold && st.phases[i].v_start_mps == W) {
        if (first < 0) first = i;
        last = i;
      }
    ASSERT_GE(first, 1) << "no hold at the limit";
    EXPECT_EQ(st.phases[first].x_start_m, x1);
    EXPECT_NE(st.phases[first - 1].kind, PhaseKind::kPower);  // a coast or a brake into the zone
    EXPECT_EQ(st.phases[first - 1].v_end_mps, W);
    if (c.cap_block >= 0) {
      // Held to the zone's end, then full power back to the block's hold speed above W.
      EXPECT_EQ(st.phases[last].x_end_m, x2);
      EXPECT_EQ(st.phases[last + 1].kind, PhaseKind::kPower);
      EXPECT_GT(c.cap_block == 0 ? V0 : V1, W);
      EXPECT_TRUE(c.cap_block == 0 ? x_pin > x2 : x_pin < x1);
    } else {
      // Through the pin: V_0 > W > V_1; the hold at W ends before the pin, a coast from it
      // through the pin to the hold at V_1 inside the zone.
      EXPECT_GT(V0, W);
      EXPECT_LT(V1, W);
      EXPECT_LT(st.phases[last].x_end_m, x_pin);
      int i = last + 1;
      EXPECT_EQ(st.phases[i].kind, PhaseKind::kCoast);
      EXPECT_EQ(st.phases[i].v_start_mps, W);
      while (i < static_cast<int>(st.phases.size()) && st.phases[i].kind == PhaseKind::kCoast) ++i;
      ASSERT_LT(i, static_cast<int>(st.phases.size()));
      EXPECT_EQ(st.phases[i].kind, PhaseKind::kHold);
      EXPECT_EQ(st.phases[i].v_start_mps, V1);
      EXPECT_GT(st.phases[i].x_start_m, x_pin);
    }
    const double mult = (c.latest ? st.d_energy_d_latest : st.d_energy_d_earliest)[c.signal];
    EXPECT_CLOSE(mult, st.blocks[1].mu - st.blocks[0].mu, 1e-12);
    EXPECT_TRUE(c.latest ? mult < 0.0 : mult > 0.0) << mult;
    EXPECT_CLOSE(st.d_energy_d_arrive, -st.blocks[1].mu, 1e-12);
    // Central differences (h = 0.01 s, as in BindingWindowsOnRollingLine...).
    const double h = 0.01;
    const EnergySlope at_pin = energy_slope(
        solver, train, track, w,
        [&](TimeWindows& v) -> double& { return (c.latest ? v.latest_s : v.earliest_s)[c.signal]; }, h);
    ASSERT_TRUE(at_pin.failure.empty()) << at_pin.failure;
    EXPECT_CLOSE(at_pin.slope, mult, 1e-6);
    const EnergySlope at_arrival =
        energy_slope(solver, train, track, w, [](TimeWindows& v) -> double& { return v.arrive_s; }, h);
    ASSERT_TRUE(at_arrival.failure.empty()) << at_arrival.failure;
    EXPECT_CLOSE(at_arrival.slope, st.d_energy_d_arrive, 1e-6);
    const EnergySlope at_departure =
        energy_slope(solver, train, track, w, [](TimeWindows& v) -> double& { return v.depart_s; }, h);
    ASSERT_TRUE(at_departure.failure.empty()) << at_departure.failure;
    EXPECT_CLOSE(at_departure.slope, st.d_energy_d_depart, 1e-6);
  }
}

// Every limit kept on a level line: each phase's speed is monotone, so its highest speed on each
// limit's stretch is at an end of the part inside it; where a phase crosses a limit change, its
// speed there from the level closed forms (the distance of a power, coast or brake arc is
// monotone in its end speed: bisection).
void expect_keeps_the_limits(const Train& train, const Track& track, const Strategy& st) {
  ASSERT_TRUE(track.is_level());
  const PhaseIntegrals I(train);
  auto speed_at = [&](const Phase& ph, double x) {
    if (ph.kind == PhaseKind::kHold) return ph.v_start_mps;
    auto dist = [&](double v) {
      return ph.kind == PhaseKind::kPower ? I.power(ph.v_start_mps, v).distance_m
             : ph.kind == PhaseKind::kCoast ? I.coast(ph.v_start_mps, v).distance_m
                                            : I.brake(ph.v_start_mps, v).distance_m;
    };
    double lo = std::min(ph.v_start_mps, ph.v_end_mps), hi = std::max(ph.v_start_mps, ph.v_end_mps);
    const bool rising = ph.v_end_mps > ph.v_start_mps;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((dist(mid) < x - ph.x_start_m) == rising ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  for (const Phase& ph : st.phases) {
    std::vector<double> cuts = {ph.x_start_m};
    for (const SpeedLimitChange& c : track.speed_limits)
      if (c.start_m > ph.x_start_m && c.start_m < ph.x_end_m) cuts.push_back(c.start_m);
    cuts.push_back(ph.x_end_m);
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double v0 = i == 0 ? ph.v_start_mps : speed_at(ph, cuts[i]);
      const double v1 = i + 2 == cuts.size() ? ph.v_end_mps : speed_at(ph, cuts[i + 1]);
      const double cap = std::min(train.max_speed_mps, track.speed_limit_mps_at(0.5 * (cuts[i] + cuts[i + 1])));
      EXPECT_LE(std::max(v0, v1), cap * (1.0 + 1e-12)) << to_string(ph.kind) << " from x = " << ph.x_start_m;
    }
  }
}

// Every signal from 24 to 36 km, a latest or an earliest time 5, 20 or 60 s from the run alone,
// at three journey times: each window is solved (forward-integrated, the bound met, every limit
// kept) or refused by name (a field in the message: a limit, the maximum speed or the window),
// never a wrong answer. Counted, so that a change in what is solved shows here.
TEST(GradedTrack, BindingWindowsOnALineWithASpeedLimitAreSolvedOrRefusedByName) {
  const SingleTrainSolver solver;
  const Train train = ttobench_virm6();
  const Track track = ttobench_speed_limit_line(120.0);
  int solved = 0, refused = 0;
  for (double T : {1600.0, 1669.0, 1750.0}) {
    const TimeWindows free = TimeWindows::unconstrained(track.n_sections(), 0.0, T);
    const Strategy alone = solver.solve(train, track, free);
    ASSERT_TRUE(alone.ok()) << alone.message;
    for (int j = 12; j <= 18; ++j)
      for (bool latest : {true, false})
        for (double shift : {5.0, 20.0, 60.0}) {
          SCOPED_TRACE("T = " + std::to_string(T) + ", " + (latest ? "latest" : "earliest") + " at signal " +
                       std::to_string(j) + " shifted " + std::to_string(shift) + " s");
          TimeWindows w = free;
          double& bound = latest ? w.latest_s[j] : w.earliest_s[j];
          bound = alone.signal_times_s[j] + (latest ? -shift : shift);
          const Strategy st = solver.solve(train, track, w);
          if (!st.ok()) {
            ++refused;
            EXPECT_TRUE(st.status == SolveStatus::kInvalidInput || st.status == SolveStatus::kNotConverged)
                << to_string(st.status);
            const bool named = st.message.find("track.speed_limit") != std::string::npos ||
                               st.message.find("train.max_speed") != std::string::npos ||
                               st.message.find("windows.") != std::string::npos;
            EXPECT_TRUE(named || st.message.find("misses its times") != std::string::npos) << st.message;
            continue;
          }
          ++solved;
          expect_matches_forward(train, track, w, st);
          EXPECT_CLOSE(st.signal_times_s[j], bound, 0.0, 1e-7);
          expect_keeps_the_limits(train, track, st);
        }
  }
  ::testing::Test::RecordProperty("refused", refused);
  std::cout << "binding windows on the 120 km/h line: " << solved << " solved, " << refused << " refused\n";
  EXPECT_EQ(solved, 94);  // the other 32: shapes at the limit not yet solved in a pinned run
  EXPECT_EQ(refused, 32);
}

#ifdef TTSEP_GRADED_WITH_REFERENCE
// The same runs against the IPOPT transcription with the same window: ttsep's energy at or
// below the reference's at K = 20 and within its mesh error |J(10) - J(20)|, one case of each
// shape (the zone in block 1, in block 0, through the pin).
TEST(GradedTrack, BindingWindowOnALineWithASpeedLimitMatchesTheReference) {
  const SingleTrainSolver solver;
  const Train train = ttobench_virm6();
  const Track track = ttobench_speed_limit_line(120.0);
  int compared = 0;
  for (const CapPinCase& c : cap_pin_cases()) {
    if (c.shift_s != 5.0 && !(c.cap_block < 0 && c.T == 1669.0 && c.signal == 15)) continue;
    SCOPED_TRACE("T = " + std::to_string(c.T) + ", " + (c.latest ? "latest" : "earliest") + " at signal " +
                 std::to_string(c.signal));
    const Strategy alone = solver.solve(train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, c.T));
    ASSERT_TRUE(alone.ok()) << alone.message;
    const TimeWindows w = cap_pin_windows(track, alone, c);
    const Strategy exact = solver.solve(train, track, w);
    ASSERT_TRUE(exact.ok()) << exact.message;
    reference::ReferenceProblem p = reference_problem(train, track, c.T);
    reference::ReferenceTrain& rt = p.trains[0];
    rt.earliest_s.assign(track.n_sections() + 1, -kInf);
    rt.latest_s.assign(track.n_sections() + 1, kInf);
    (c.latest ? rt.latest_s : rt.earliest_s)[c.signal] = c.latest ? w.latest_s[c.signal] : w.earliest_s[c.signal];
    const std::vector<double> e = reference_energies(p, {10.0, 20.0});
    ASSERT_FALSE(e.empty());
    EXPECT_LE(exact.energy, e[1] * (1.0 + 1e-9)) << exact.energy << " " << e[1];
    EXPECT_LE(e[1] - exact.energy, std::abs(e[0] - e[1])) << exact.energy << " " << e[0] << " " << e[1];
    std::cout.precision(10);
    std::cout << "T = " << c.T << ", " << (c.latest ? "latest" : "earliest") << " at signal " << c.signal
              << ": exact " << exact.energy << ", reference K = 10, 20: " << e[0] << ", " << e[1] << "\n";
    ++compared;
  }
  EXPECT_EQ(compared, 3);
}
#endif

// TTOBench's reference line (48.5 km, a 10 km section of +-5 per mille from 25 km; signals every
// 2 km) with its VIRM6 (391 t, rho 6 %, 2157 kW, 213.9 kN, 0.66 m/s^2, Davis 5.854 kN,
// 0.0206 kN/(km/h), 0.001 kN/(km/h)^2, 140 km/h, the line's limit 140 km/h): a force-limited
// start, inactive limits, a steep downhill. Where the hold at V covers the section on both
// variants (non-steep), the two optima differ by the potential energy alone: the same run,
// J(+5) - J(-5) = 2 a L with a = g 5/1000/(1 + rho), L = 10 km.
TEST(GradedTrack, TtobenchReferenceLineWithVirm6) {
  const double m = 391000.0 * 1.06;
  Train train{2157e3 / m, 0.66, 5854.0 / m, 20.6 * 3.6 / m, 1.0 * 3.6 * 3.6 / m};
  train.force_limit_mps2 = 213.9e3 / m;
  train.max_speed_mps = 140.0 / 3.6;
  train.rotating_mass_factor = 0.06;
  train.mass_kg = 391000.0;
  Track line;
  for (double x = 0.0; x < 48531.0; x += 2000.0) line.signals_m.push_back(x);
  line.signals_m.push_back(48531.0);
  line.speed_limits = {{0.0, 140.0 / 3.6}};
  const SingleTrainSolver solver;
  for (double T : {1600.0, 1800.0}) {
    const TimeWindows w = TimeWindows::unconstrained(line.n_sections(), 0.0, T);
    Track down = line, up = line;
    down.gradients = {{0.0, 0.0}, {25000.0, -5.0}, {35000.0, 0.0}};
    up.gradients = {{0.0, 0.0}, {25000.0, 5.0}, {35000.0, 0.0}};
    const Strategy d = solver.solve(train, down, w), u = solver.solve(train, up, w);
    ASSERT_TRUE(d.ok()) << d.message;
    ASSERT_TRUE(u.ok()) << u.message;
    expect_matches_forward(train, down, w, d);
    expect_matches_forward(train, up, w, u);
    EXPECT_CLOSE(d.hold_speeds_mps[0], u.hold_speeds_mps[0], 1e-9);
    const double a = 9.81 * 5.0 / (1000.0 * 1.06);
    EXPECT_CLOSE(u.energy - d.energy, 2.0 * a * 10000.0, 1e-9);
  }
  // At 2000 s the hold speed (~26 m/s) is below the downhill's equilibrium speed (~29.4 m/s):
  // steep, a coast before it.
  Track down = line;
  down.gradients = {{0.0, 0.0}, {25000.0, -5.0}, {35000.0, 0.0}};
  const TimeWindows w = TimeWindows::unconstrained(line.n_sections(), 0.0, 2000.0);
  const Strategy st = solver.solve(train, down, w);
  ASSERT_TRUE(st.ok()) << st.message;
  expect_matches_forward(train, down, w, st);
  bool coast_before = false;
  for (size_t i = 1; i < st.phases.size(); ++i)
    if (st.phases[i - 1].kind == PhaseKind::kHold && st.phases[i].kind == PhaseKind::kCoast &&
        st.phases[i].x_start_m < 25000.0 && st.phases[i].x_start_m > 20000.0)
      coast_before = true;
  EXPECT_TRUE(coast_before);
}

// What is not solved exactly is refused by name; level track never reaches the graded path.
// A window that binds on a constant gradient: the graded path's two blocks against the level
// engine's pinned chain with r0 - a (latest and earliest times, uphill and downhill).
TEST(GradedTrack, BindingWindowOnConstantGradientIsLevelTrackWithShiftedResistance) {
  const SingleTrainSolver solver;
  int compared = 0;
  for (double permille : {3.0, -0.5}) {
    Track graded{{0.0, 8000.0, 20000.0, 30000.0}};
    graded.gradients = {{0.0, permille}};
    const Train train = seed_train();
    Train shifted = train;
    shifted.r0_mps2 -= train.gradient_accel_mps2(permille);
    const Track level{graded.signals_m};
    const TimeWindows free = TimeWindows::unconstrained(3, 0.0, 1800.0);
    const Strategy alone = solver.solve(train, graded, free);
    ASSERT_TRUE(alone.ok()) << alone.message;
    for (int j : {1, 2}) {
      for (bool latest : {true, false}) {
        TimeWindows w = free;
        if (latest) w.latest_s[j] = alone.signal_times_s[j] - 15.0;
        else w.earliest_s[j] = alone.signal_times_s[j] + 15.0;
        const Strategy g = solver.solve(train, graded, w);
        const Strategy l = solver.solve(shifted, level, w);
        ASSERT_TRUE(l.ok()) << l.message;
        ASSERT_TRUE(g.ok()) << permille << " j " << j << " latest " << latest << ": " << g.message;
        ++compared;
        ASSERT_EQ(g.blocks.size(), 2u);
        ASSERT_EQ(l.blocks.size(), 2u);
        EXPECT_CLOSE(g.energy, l.energy, 1e-10) << permille << " j " << j << " latest " << latest;
        for (int b = 0; b < 2; ++b)
          EXPECT_CLOSE(g.blocks[b].hold_speed_mps, l.blocks[b].hold_speed_mps, 1e-9);
        const auto& gm = latest ? g.d_energy_d_latest : g.d_energy_d_earliest;
        const auto& lm = latest ? l.d_energy_d_latest : l.d_energy_d_earliest;
        EXPECT_CLOSE(gm[j], lm[j], 1e-8);
        EXPECT_CLOSE(g.d_energy_d_arrive, l.d_energy_d_arrive, 1e-8);
        EXPECT_CLOSE(g.d_energy_d_depart, l.d_energy_d_depart, 1e-8);
        for (int k = 1; k < 3; ++k) EXPECT_CLOSE(g.signal_times_s[k], l.signal_times_s[k], 1e-10);
      }
    }
  }
  EXPECT_EQ(compared, 8);
}

// Binding windows on a rolling line: the controls forward-integrated, the pinned signal at its
// bound, and the multiplier against a central difference of J in the bound.
TEST(GradedTrack, BindingWindowsOnRollingLineMatchForwardIntegrationAndDifferences) {
  const SingleTrainSolver solver;
  const Track track = rolling_line();
  const Train train = seed_train();
  const TimeWindows free = TimeWindows::unconstrained(track.n_sections(), 0.0, 1800.0);
  const Strategy alone = solver.solve(train, track, free);
  ASSERT_TRUE(alone.ok()) << alone.message;
  int solved = 0, refused = 0;
  for (int j = 1; j < track.n_sections(); ++j) {
    for (bool latest : {true, false}) {
      for (double shift : {5.0, 30.0}) {
        TimeWindows w = free;
        double& bound = latest ? w.latest_s[j] : w.earliest_s[j];
        bound = alone.signal_times_s[j] + (latest ? -shift : shift);
        const Strategy st = solver.solve(train, track, w);
        if (st.status == SolveStatus::kInvalidInput &&
            st.message.find("no hold after the pin") != std::string::npos) {
          ++refused;  // a final block too short for a hold: refused by name where not solved
          continue;
        }
        ASSERT_TRUE(st.ok()) << "j " << j << " latest " << latest << " shift " << shift << ": " << st.message;
        ++solved;
        // j = 4 (6 km before x_n): the final block has no hold (a coast, or full power then a
        // coast, from before the pin into the final brake), as the level engine's "pure" and
        // "peak" final blocks; mu = psi(V) at its tangent point still.
        ASSERT_EQ(st.blocks.size(), 2u);
        EXPECT_EQ(st.blocks[1].has_hold, j != 4) << "j " << j << " latest " << latest << " shift " << shift;
        if (j == 4) {
          EXPECT_EQ(st.blocks[1].hold_length_m, 0.0);
          for (const Phase& ph : st.phases) {
            if (ph.x_start_m >= track.signals_m[4]) {
              EXPECT_NE(ph.kind, PhaseKind::kHold);
            }
          }
        }
        if (st.blocks[1].has_hold) {
          EXPECT_CLOSE(st.blocks[1].mu, train.psi(st.blocks[1].hold_speed_mps), 1e-12);
        }
        EXPECT_GT(st.energy, alone.energy);
        expect_matches_forward(train, track, w, st);
        EXPECT_CLOSE(st.signal_times_s[j], bound, 0.0, 1e-7);
        const double m = (latest ? st.d_energy_d_latest : st.d_energy_d_earliest)[j];
        EXPECT_TRUE(latest ? m < 0.0 : m > 0.0) << m;
        // Central difference with h = 0.01 s: truncation ~ J''' h^2, and the nested roots'
        // noise in J (~1e-12 J) over 2h; 1e-6 relative is above both and far below a wrong
        // multiplier (mu2 - mu1 changes by percent over the shifts tested).
        const double h = 0.01;
        const EnergySlope at_pin = energy_slope(
            solver, train, track, w, [&](TimeWindows& v) -> double& { return latest ? v.latest_s[j] : v.earliest_s[j]; }, h);
        ASSERT_TRUE(at_pin.failure.empty()) << at_pin.failure;
        EXPECT_CLOSE(at_pin.slope, m, 1e-6) << "j " << j << " latest " << latest;
        // dJ/dt_n against a difference too: the second block's price of time.
        const EnergySlope at_arrival =
            energy_slope(solver, train, track, w, [](TimeWindows& v) -> double& { return v.arrive_s; }, h);
        ASSERT_TRUE(at_arrival.failure.empty()) << at_arrival.failure;
        EXPECT_CLOSE(at_arrival.slope, st.d_energy_d_arrive, 1e-6);
      }
    }
  }
  ::testing::Test::RecordProperty("refused", refused);
  EXPECT_EQ(solved, 16);  // j = 4 (6 km before x_n) too: a final block without a hold
  EXPECT_EQ(refused, 0);
}

// Several binding windows (the active set grows by the most violated window): on a constant
// gradient against the level engine, on the rolling line forward-integrated with every
// multiplier against a central difference.
TEST(GradedTrack, SeveralBindingWindows) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  struct Case {
    int j1;
    bool latest1;
    double shift1;
    int j2;
    bool latest2;
    double shift2;
  };
  // shift: seconds towards binding from the run alone's time at the signal.
  // Both bind: pinning the one missed most leaves the other missed (the second case pins x_2
  // first, then x_1; the third x_3, then x_2).
  const std::vector<Case> cases = {{1, true, 20.0, 3, false, 20.0},
                                   {1, true, 40.0, 2, true, 50.0},
                                   {2, false, 40.0, 3, false, 50.0}};
  auto windows_of = [](const Strategy& alone, const Case& c, double T) {
    TimeWindows w = TimeWindows::unconstrained(static_cast<int>(alone.signal_times_s.size()) - 1, 0.0, T);
    (c.latest1 ? w.latest_s : w.earliest_s)[c.j1] = alone.signal_times_s[c.j1] + (c.latest1 ? -c.shift1 : c.shift1);
    (c.latest2 ? w.latest_s : w.earliest_s)[c.j2] = alone.signal_times_s[c.j2] + (c.latest2 ? -c.shift2 : c.shift2);
    return w;
  };
  {
    Track graded{{0.0, 6000.0, 12000.0, 18000.0, 24000.0}};
    graded.gradients = {{0.0, 2.0}};
    Train shifted = train;
    shifted.r0_mps2 -= train.gradient_accel_mps2(2.0);
    const Track level{graded.signals_m};
    const Strategy alone = solver.solve(train, graded, TimeWindows::unconstrained(4, 0.0, 1500.0));
    ASSERT_TRUE(alone.ok()) << alone.message;
    for (const Case& c : cases) {
      const TimeWindows w = windows_of(alone, c, 1500.0);
      const Strategy g = solver.solve(train, graded, w), l = solver.solve(shifted, level, w);
      ASSERT_TRUE(l.ok()) << l.message;
      ASSERT_TRUE(g.ok()) << g.message;
      ASSERT_EQ(g.blocks.size(), l.blocks.size());
      EXPECT_EQ(g.blocks.size(), 3u) << c.j1 << " " << c.j2 << ": " << g.message;
      EXPECT_CLOSE(g.energy, l.energy, 1e-10);
      EXPECT_EQ(g.active, l.active);
      EXPECT_EQ(g.active_bound, l.active_bound);
      for (int j = 1; j < 4; ++j) {
        EXPECT_CLOSE(g.d_energy_d_latest[j], l.d_energy_d_latest[j], 1e-8, 1e-10) << j;
        EXPECT_CLOSE(g.d_energy_d_earliest[j], l.d_energy_d_earliest[j], 1e-8, 1e-10) << j;
        EXPECT_CLOSE(g.signal_times_s[j], l.signal_times_s[j], 1e-10);
      }
    }
  }
  const Track track = rolling_line();
  const Strategy alone = solver.solve(train, track, TimeWindows::unconstrained(5, 0.0, 1800.0));
  ASSERT_TRUE(alone.ok()) << alone.message;
  for (const Case& c : cases) {
    const TimeWindows w = windows_of(alone, c, 1800.0);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    EXPECT_EQ(st.blocks.size(), 3u) << c.j1 << " " << c.j2 << ": " << st.message;
    // The active set as the level engine reports it (app/output.cpp, the outer certificate).
    ASSERT_EQ(st.active.size(), 2u);
    EXPECT_EQ(st.active[0], std::min(c.j1, c.j2));
    EXPECT_EQ(st.active[1], std::max(c.j1, c.j2));
    EXPECT_EQ(st.active_bound[0], c.latest1 ? BoundKind::kLatest : BoundKind::kEarliest);
    expect_matches_forward(train, track, w, st);
    for (const auto& [j, latest] : {std::pair{c.j1, c.latest1}, std::pair{c.j2, c.latest2}}) {
      const double m = (latest ? st.d_energy_d_latest : st.d_energy_d_earliest)[j];
      EXPECT_TRUE(latest ? m < 0.0 : m > 0.0) << m;
      const double h = 0.01;  // as in BindingWindowsOnRollingLine...
      const EnergySlope at_pin = energy_slope(
          solver, train, track, w, [&](TimeWindows& v) -> double& { return (latest ? v.latest_s : v.earliest_s)[j]; }, h);
      ASSERT_TRUE(at_pin.failure.empty()) << at_pin.failure;
      EXPECT_CLOSE(at_pin.slope, m, 1e-6) << "j " << j;
    }
  }
}

TEST(GradedTrack, UnsupportedInputIsRefusedByName) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  Track steep{{0.0, 10000.0, 20000.0}};
  steep.gradients = {{0.0, 0.0}, {16000.0, 25.0}};  // steep to the end: not yet solved
  Strategy st = solver.solve(train, steep, TimeWindows::unconstrained(2, 0.0, 1000.0));
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("track.gradient"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("x = 16000"), std::string::npos) << st.message;

  Track mixed{{0.0, 10000.0, 20000.0}};
  mixed.gradients = {{0.0, 0.0}, {4000.0, -6.0}, {5000.0, 25.0}, {6000.0, 0.0}};
  st = solver.solve(train, mixed, TimeWindows::unconstrained(2, 0.0, 1000.0));
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("steep downhill next to a steep uphill at x = 5000"), std::string::npos)
      << st.message;

  Track graded = steep;
  graded.gradients = {{0.0, 1.0}};
  const Strategy alone = solver.solve(train, graded, TimeWindows::unconstrained(2, 0.0, 1200.0));
  ASSERT_TRUE(alone.ok()) << alone.message;
  TimeWindows w = TimeWindows::unconstrained(2, 0.0, 1200.0);
  w.latest_s[1] = alone.signal_times_s[1] - 10.0;  // binds: solved (BindingWindow* above)
  st = solver.solve(train, graded, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(st.blocks.size(), 2u);
  w.latest_s[1] = alone.signal_times_s[1] + 10.0;  // does not bind: the same optimum
  st = solver.solve(train, graded, w);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(st.energy, alone.energy);

  st = solver.solve(train, graded, TimeWindows::unconstrained(2, 0.0, 500.0));  // below the fastest run
  EXPECT_EQ(st.status, SolveStatus::kInfeasible);
  EXPECT_EQ(st.violation.bound, BoundKind::kArrival);
  EXPECT_GT(st.violation.seconds, 0.0);
  const FastestRun fr = fastest_run(PhaseIntegrals(train), graded);
  ASSERT_TRUE(fr.ok());
  // Just above the fastest run: feasible, but power meets the coast (no hold yet).
  st = solver.solve(train, graded, TimeWindows::unconstrained(2, 0.0, fr.journey_time_s() + 1.0));
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("windows.arrive_s"), std::string::npos) << st.message;
  TimeWindows early = TimeWindows::unconstrained(2, 0.0, 1200.0);
  early.latest_s[1] = 0.5 * fr.signal_times_s[1];  // no run passes x_1 that early
  st = solver.solve(train, graded, early);
  EXPECT_EQ(st.status, SolveStatus::kInfeasible);
  EXPECT_EQ(st.violation.signal, 1);

  // A speed limit the run alone exceeds binds: a zone below the hold speed is held at the limit
  // (HoldAtASpeedLimitBelowTheHoldSpeed); two adjacent limits both below it are not yet solved
  // (refused); one the run keeps is inactive (the same optimum), on graded and on level track.
  Track limited = graded;
  limited.speed_limits = {{0.0, kInf}, {5000.0, 15.0}, {8000.0, kInf}};
  st = solver.solve(train, limited, TimeWindows::unconstrained(2, 0.0, 1200.0));
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_GT(st.energy, alone.energy);
  limited.speed_limits = {{0.0, kInf}, {5000.0, 15.0}, {6000.0, 14.0}, {8000.0, kInf}};
  st = solver.solve(train, limited, TimeWindows::unconstrained(2, 0.0, 1200.0));
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("track.speed_limit: the limit of 14 m/s from x = 6000 m binds"),
            std::string::npos)
      << st.message;
  EXPECT_NE(st.message.find("on a hold speed above the limit"), std::string::npos) << st.message;
  // A limit above the hold speed that the coast on a steep downhill exceeds: the other kind.
  Track downhill_limited = steep_line(-6.0);
  const Strategy down_alone = solver.solve(train, downhill_limited, TimeWindows::unconstrained(2, 0.0, 1000.0));
  ASSERT_TRUE(down_alone.ok()) << down_alone.message;
  double v_top = 0.0;
  for (const Phase& ph : down_alone.phases) v_top = std::max({v_top, ph.v_start_mps, ph.v_end_mps});
  ASSERT_GT(v_top, down_alone.hold_speeds_mps[0] + 0.2);
  // A limit that the coast on the steep downhill would pass (W > V) is now solved, the coast
  // touching it (BrakingHoldAtASpeedLimitOnASteepDownhill); one the run would have to hold
  // below its hold speed across a steep downhill is still refused by name.
  downhill_limited.speed_limits = {{0.0, kInf}, {3000.0, v_top - 0.1}, {8000.0, kInf}};
  st = solver.solve(train, downhill_limited, TimeWindows::unconstrained(2, 0.0, 1000.0));
  ASSERT_TRUE(st.ok()) << st.message;
  expect_matches_forward(train, downhill_limited, TimeWindows::unconstrained(2, 0.0, 1000.0), st);
  Track steeper_limited = steep_line(-10.0);
  steeper_limited.speed_limits = {{0.0, kInf}, {3000.0, 24.0}, {8000.0, kInf}};
  st = solver.solve(train, steeper_limited, TimeWindows::unconstrained(2, 0.0, 1000.0));
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("on a coast arc above the hold speed"), std::string::npos) << st.message;
  limited.speed_limits = {{0.0, kInf}, {5000.0, alone.hold_speeds_mps[0] + 0.01}};
  st = solver.solve(train, limited, TimeWindows::unconstrained(2, 0.0, 1200.0));
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(st.energy, alone.energy);
  // The maximum speed below the hold speed: held at it (HoldAtTheLinesHighestSpeedLimit); one
  // that the coast on a steep downhill exceeds is refused by name.
  Train slow = train;
  slow.max_speed_mps = alone.hold_speeds_mps[0] - 0.01;
  st = solver.solve(slow, graded, TimeWindows::unconstrained(2, 0.0, 1200.0));
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_GT(st.energy, alone.energy);
  slow.max_speed_mps = v_top - 0.1;  // the coast touches it (now solved)
  st = solver.solve(slow, steep_line(-6.0), TimeWindows::unconstrained(2, 0.0, 1000.0));
  ASSERT_TRUE(st.ok()) << st.message;
  expect_matches_forward(slow, steep_line(-6.0), TimeWindows::unconstrained(2, 0.0, 1000.0), st);
  // The final coast across a steep downhill that passes the maximum speed: now held there by the
  // brake (docs/inner-solver.md "a final coast into limits"); where the downhill reaches x_n (the
  // braking hold would too), refused by name.
  slow.max_speed_mps = 24.0;
  Track final_steep{{0.0, 10000.0, 20000.0}};
  final_steep.gradients = {{0.0, 0.0}, {7000.0, -10.0}, {10000.0, 0.0}};
  st = solver.solve(slow, final_steep, TimeWindows::unconstrained(2, 0.0, 1100.0));
  ASSERT_TRUE(st.ok()) << st.message;
  expect_matches_forward(slow, final_steep, TimeWindows::unconstrained(2, 0.0, 1100.0), st);
  for (const Phase& ph : st.phases) EXPECT_LE(std::max(ph.v_start_mps, ph.v_end_mps), 24.0 * (1.0 + 1e-12));
  final_steep.gradients = {{0.0, 0.0}, {16000.0, -10.0}};
  st = solver.solve(slow, final_steep, TimeWindows::unconstrained(2, 0.0, 1050.0));
  EXPECT_EQ(st.status, SolveStatus::kInvalidInput);
  EXPECT_NE(st.message.find("train.max_speed"), std::string::npos) << st.message;
  Track level{graded.signals_m};
  level.speed_limits = {{0.0, 30.0}};
  const Strategy level_alone = solver.solve(train, Track{graded.signals_m}, TimeWindows::unconstrained(2, 0.0, 1200.0));
  st = solver.solve(train, level, TimeWindows::unconstrained(2, 0.0, 1200.0));
  ASSERT_TRUE(st.ok() && level_alone.ok()) << st.message;
  EXPECT_CLOSE(st.energy, level_alone.energy, 1e-10);  // the two engines agree
  Train weak = train;  // a force limit that cannot even start the train on 25 per mille
  weak.force_limit_mps2 = 0.2;
  Track uphill = graded;
  uphill.gradients = {{0.0, 25.0}, {3000.0, 0.0}};
  st = solver.solve(weak, uphill, TimeWindows::unconstrained(2, 0.0, 1500.0));
  EXPECT_EQ(st.status, SolveStatus::kInfeasible);
  EXPECT_NE(st.message.find("cannot start"), std::string::npos) << st.message;
}

// ---- Binding speed limits (issue 14): a hold at the cap W < V ----

// TTOBench's VIRM6 (as in TtobenchReferenceLineWithVirm6).
Train ttobench_virm6() {
  const double m = 391000.0 * 1.06;
  Train train{2157e3 / m, 0.66, 5854.0 / m, 20.6 * 3.6 / m, 1.0 * 3.6 * 3.6 / m};
  train.force_limit_mps2 = 213.9e3 / m;
  train.max_speed_mps = 140.0 / 3.6;
  train.rotating_mass_factor = 0.06;
  train.mass_kg = 391000.0;
  return train;
}

// TTOBench's 00_var_speed_limit_W line (data/ttobench/tracks/00_var_speed_limit_100.json: level,
// 48.5 km, 140 km/h with W km/h on [25, 35) km), signals every 2 km; gradients optional.
Track ttobench_speed_limit_line(double w_kmh) {
  Track line;
  for (double x = 0.0; x < 48531.0; x += 2000.0) line.signals_m.push_back(x);
  line.signals_m.push_back(48531.0);
  line.speed_limits = {{0.0, 140.0 / 3.6}, {25000.0, w_kmh / 3.6}, {35000.0, 140.0 / 3.6}};
  return line;
}

// The phases of the piece at a cap [x1, x2) at W: the index of the first hold at W and of the
// first arc after the last one; -1 where the strategy has no hold at W from x1 to x2.
std::pair<int, int> cap_hold(const Strategy& st, double x1, double x2, double W) {
  int first = -1, last = -1;
  for (int i = 0; i < static_cast<int>(st.phases.size()); ++i) {
    const Phase& ph = st.phases[i];
    if (ph.kind == PhaseKind::kHold && ph.v_start_mps == W) {
      if (first < 0) first = i;
      last = i;
    }
  }
  if (first < 0 || st.phases[first].x_start_m != x1 || st.phases[last].x_end_m != x2) return {-1, -1};
  return {first, last + 1};
}

// A zone W < V in the line: hold V, coast (and brake) to W exactly at x1, hold W to x2, full
// power to V, hold V. Forward integration, the shape, the limits kept, dJ/dt_n and dJ/dt_0
// against central differences, and J + mu T in the coast point (a family of runs of the same
// time that coast earlier or later into the cap, forward-integrated, never cheaper).
TEST(GradedTrack, HoldAtASpeedLimitBelowTheHoldSpeed) {
  const SingleTrainSolver solver;
  const Train train = ttobench_virm6();
  int perturbed = 0;
  struct Case {
    double w_kmh, T;
    std::vector<GradientChange> gradients;
  };
  // 1608.4 s: journey factor 1.1 of the fastest run on the 100 km/h line (results/bench/
  // real-lines.md); the graded case puts gradient changes into the approach, the cap and the
  // power after it (costate jumps on every piece).
  for (const Case& c : {Case{100.0, 1608.4, {}}, Case{120.0, 1550.0, {}}, Case{110.0, 1700.0, {}},
                        Case{100.0, 1650.0, {{0.0, 0.0}, {24000.0, 2.0}, {30000.0, -1.0}, {35500.0, 1.5}, {37000.0, 0.0}}}}) {
    Track track = ttobench_speed_limit_line(c.w_kmh);
    track.gradients = c.gradients;
    const double W = c.w_kmh / 3.6;
    const TimeWindows w = TimeWindows::unconstrained(track.n_sections(), 0.0, c.T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << c.w_kmh << " km/h, T = " << c.T << ": " << st.message;
    expect_matches_forward(train, track, w, st);
    const double V = st.hold_speeds_mps[0];
    ASSERT_GT(V, W + 0.5);  // the limit binds
    const auto [first, after] = cap_hold(st, 25000.0, 35000.0, W);
    ASSERT_GE(first, 1) << "no hold at the limit on [25, 35) km";
    // Before it a coast or a brake ending at W at x1; after it full power from W.
    EXPECT_NE(st.phases[first - 1].kind, PhaseKind::kPower);
    EXPECT_EQ(st.phases[first - 1].v_end_mps, W);
    EXPECT_EQ(st.phases[after].kind, PhaseKind::kPower);
    EXPECT_EQ(st.phases[after].v_start_mps, W);
    for (const Phase& ph : st.phases)
      EXPECT_LE(std::max(ph.v_start_mps, ph.v_end_mps),
                std::min(train.max_speed_mps, track.speed_limit_mps_at(ph.x_start_m)) * (1.0 + 1e-12));
    // h = 0.125 s: the difference quotient's error scales as h^2 (2.4e-7 J/kg/s at h = 0.125,
    // 9.5e-7 at 0.25, 1.5e-5 at 1: truncation, the third derivative larger with the cap),
    // rounding 1e-12 J / h.
    const double h = 0.125;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, c.T), st, h);
    const Strategy late = solver.solve(train, track, TimeWindows::unconstrained(track.n_sections(), h, c.T));
    const Strategy early = solver.solve(train, track, TimeWindows::unconstrained(track.n_sections(), -h, c.T));
    ASSERT_TRUE(late.ok() && early.ok());
    EXPECT_CLOSE(st.d_energy_d_depart, (late.energy - early.energy) / (2.0 * h), 1e-6);
    if (!track.gradients.empty()) continue;
    // The coast point x_a (level track: closed forms of the level train). Earlier: the coast
    // reaches W before x1 and holds W to it; later: coast to u, brake from u to W at x1 (u the
    // root of the distances). The approach phases from x_a to x1 are rewritten in place (the
    // unused ones empty), then the final coast and brake keep the stop and the arrival.
    int h_idx = first - 1;
    while (h_idx >= 0 && st.phases[h_idx].kind != PhaseKind::kHold) --h_idx;
    ASSERT_GE(h_idx, 0);
    if (first - 1 - h_idx < 2) continue;  // room for two phases in the approach
    ++perturbed;
    const double x_a = st.phases[h_idx].x_end_m, x1 = 25000.0;
    const PhaseIntegrals I(train);
    const int first_hold = first;
    auto approach = [&, h_idx, first_hold](std::vector<Phase>& phases, double p) {
      const double xs = x_a + p;
      phases[h_idx].x_end_m = xs;
      for (int i = h_idx + 1; i < first_hold; ++i) phases[i].x_start_m = phases[i].x_end_m = x1;  // empty
      Phase& c1 = phases[h_idx + 1];
      Phase& c2 = phases[first_hold - 1];
      c1.kind = PhaseKind::kCoast;
      c1.x_start_m = xs;
      c1.v_start_mps = V;
      c2 = Phase{};
      c2.x_end_m = x1;
      if (p < 0.0) {
        const double x_w = xs + I.coast(V, W).distance_m;
        c1.x_end_m = x_w;
        c1.v_end_mps = W;
        c2.kind = PhaseKind::kHold;
        c2.x_start_m = x_w;
        c2.v_start_mps = c2.v_end_mps = W;
      } else {
        const double L = x1 - xs;
        double lo = W, hi = V;  // coast + brake distance decreases in u
        for (int it = 0; it < 200; ++it) {
          const double u = 0.5 * (lo + hi);
          (I.coast(V, u).distance_m + I.brake(u, W).distance_m > L ? lo : hi) = u;
        }
        const double u = 0.5 * (lo + hi);
        c1.x_end_m = xs + I.coast(V, u).distance_m;
        c1.v_end_mps = u;
        c2.kind = PhaseKind::kBrake;
        c2.x_start_m = c1.x_end_m;
        c2.v_start_mps = u;
        c2.v_end_mps = W;
      }
    };
    auto excess = excess_of_perturbed_runs(train, track, w, st, approach, {-100.0, -20.0, 20.0, 100.0});
    // The coast reaches W at x1 with alpha > 0 (u = mu / lambda < W: no brake): the optimum is
    // at the end of the family's admissible range (a brake from u > W), so the excess is of
    // first order on both sides, never below the ODE's error.
    for (double p : {-100.0, -20.0, 20.0, 100.0}) EXPECT_GT(excess[p], 1e-8 * st.energy) << p;
    EXPECT_GT(excess[-100.0], 2.0 * excess[-20.0]);
    EXPECT_GT(excess[100.0], 2.0 * excess[20.0]);
  }
  EXPECT_GE(perturbed, 2);
}

#ifdef TTSEP_GRADED_WITH_REFERENCE
// The hold at the limit against the IPOPT transcription: VIRM6 on TTOBench's 100 km/h line at
// journey factor 1.1. The transcription's energy approaches the exact one from above, within its
// last mesh step.
TEST(GradedTrack, HoldAtASpeedLimitMatchesTheReference) {
  const SingleTrainSolver solver;
  const Train train = ttobench_virm6();
  const Track track = ttobench_speed_limit_line(100.0);
  const double T = 1608.4;
  const Strategy exact = solver.solve(train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, T));
  ASSERT_TRUE(exact.ok()) << exact.message;
  const reference::ReferenceProblem p = reference_problem(train, track, T);
  const std::vector<double> e = reference_energies(p, {5.0, 10.0});
  ASSERT_FALSE(e.empty());
  EXPECT_LT(std::abs(e[1] - exact.energy), std::abs(e[0] - exact.energy));
  EXPECT_LE(exact.energy, e[1] * (1.0 + 1e-9));  // at or below the transcription
  EXPECT_LE(std::abs(e[1] - exact.energy), std::abs(e[1] - e[0])) << exact.energy << " " << e[1];
  std::cout << "hold at a speed limit: exact " << exact.energy << ", reference K = 5, 10: " << e[0]
            << ", " << e[1] << "\n";
}
#endif

// The line's highest cap below the speed the journey needs (TTOBench's VIRM6 at journey factor
// 1.05 on the reference line +-5 per mille, and on the 110 km/h line: its maximum speed and the
// line's limit, 140 km/h, from x_0): no hold at V is left; the run powers to the cap, holds it
// (and the lower cap at its limit), coasts from the cap where alpha = W (the line through
// phi_a(W) with slope (phi_a(W) + mu) / W), brakes where alpha = 0. mu is free: it is the root
// of the journey time, and dJ/dt_n = -mu is checked against central differences. Forward
// integration, the IPOPT reference, and runs of the same time that hold below the cap never
// cheaper.
TEST(GradedTrack, HoldAtTheLinesHighestSpeedLimit) {
  const SingleTrainSolver solver;
  const Train train = ttobench_virm6();
  const double W = 140.0 / 3.6;
  std::vector<Track> lines;
  for (double permille : {5.0, -5.0}) {
    Track t = ttobench_speed_limit_line(140.0);
    t.speed_limits = {{0.0, W}};
    t.gradients = {{0.0, 0.0}, {25000.0, permille}, {35000.0, 0.0}};
    lines.push_back(t);
  }
  lines.push_back(ttobench_speed_limit_line(110.0));
  for (const Track& track : lines) {
    const FastestRun fr = fastest_run(PhaseIntegrals(train), track);
    ASSERT_TRUE(fr.ok());
    const double T = 1.05 * fr.journey_time_s();
    const TimeWindows w = TimeWindows::unconstrained(track.n_sections(), 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_matches_forward(train, track, w, st);
    // Every hold at a cap: W, or the lower limit on [25, 35) km.
    int holds = 0;
    for (const Phase& ph : st.phases) {
      EXPECT_LE(std::max(ph.v_start_mps, ph.v_end_mps),
                std::min(train.max_speed_mps, track.speed_limit_mps_at(ph.x_start_m)) * (1.0 + 1e-12));
      if (ph.kind != PhaseKind::kHold) continue;
      ++holds;
      EXPECT_EQ(ph.v_start_mps, std::min(W, track.speed_limit_mps_at(ph.x_start_m)));
    }
    EXPECT_GT(holds, 0);
    // mu above psi(W): the hold at W is a constrained one (the unconstrained would be faster).
    EXPECT_GT(-st.d_energy_d_arrive, train.psi(W));
    // h = 0.125 s as in HoldAtASpeedLimitBelowTheHoldSpeed.
    const double h = 0.125;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, T), st, h);
    // Holding dv below the cap everywhere (the final coast and brake moved to keep the stop and
    // the arrival): feasible, and dearer at first order.
    auto below = [&track, W](std::vector<Phase>& phases, double dv) {
      for (Phase& ph : phases)
        if (ph.kind == PhaseKind::kHold && ph.v_start_mps == W) ph.v_start_mps = ph.v_end_mps = W - dv;
    };
    if (track.speed_limits.size() == 1) {
      auto excess = excess_of_perturbed_runs(train, track, w, st, below, {0.01, 0.05});
      EXPECT_GT(excess[0.01], 1e-8 * st.energy);
      EXPECT_GT(excess[0.05], 2.0 * excess[0.01]);  // first order: ~5 times
    }
#ifdef TTSEP_GRADED_WITH_REFERENCE
    const reference::ReferenceProblem p = reference_problem(train, track, T);
    const std::vector<double> e = reference_energies(p, {10.0, 20.0, 40.0});
    ASSERT_FALSE(e.empty());
    EXPECT_LT(std::abs(e[1] - st.energy), std::abs(e[0] - st.energy));
    EXPECT_LT(std::abs(e[2] - st.energy), std::abs(e[1] - st.energy));
    EXPECT_LE(st.energy, e[2] * (1.0 + 1e-9));
    EXPECT_LE(std::abs(e[2] - st.energy), std::abs(e[2] - e[1])) << st.energy << " " << e[2];
    std::cout << "hold at the highest cap: exact " << st.energy << ", reference K = 10, 20, 40: " << e[0]
              << ", " << e[1] << ", " << e[2] << "\n";
#endif
  }
}

// The power from rest passes a cap below the hold speed (TTOBench's SE_Vasteras_Kolback has
// 130 km/h on [363, 1326) m, where the power from rest of FLIRT and KISS exceeds it): the power
// ends where the speed is W inside the cap (alpha = W: its line through phi_a(W)), holds W to
// the cap's end, powers to V. The seed train on a level line with 15 m/s on [300, 2500) m:
// forward integration, the shape, central differences, runs that hold below the cap dearer at
// first order, and the IPOPT reference.
TEST(GradedTrack, PowerFromRestHoldsACapItPasses) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  Track track{{0.0, 5000.0, 10000.0, 20000.0}};
  track.speed_limits = {{0.0, kInf}, {300.0, 15.0}, {2500.0, kInf}};
  const double W = 15.0;
  for (double T : {1000.0, 1200.0}) {
    const TimeWindows w = TimeWindows::unconstrained(track.n_sections(), 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_matches_forward(train, track, w, st);
    const double V = st.hold_speeds_mps[0];
    ASSERT_GT(V, W + 1.0);
    ASSERT_GE(st.phases.size(), 4u);
    EXPECT_EQ(st.phases[0].kind, PhaseKind::kPower);
    EXPECT_EQ(st.phases[0].v_end_mps, W);
    EXPECT_GT(st.phases[0].x_end_m, 300.0);
    EXPECT_EQ(st.phases[1].kind, PhaseKind::kHold);
    EXPECT_EQ(st.phases[1].v_start_mps, W);
    EXPECT_EQ(st.phases[1].x_end_m, 2500.0);
    EXPECT_EQ(st.phases[2].kind, PhaseKind::kPower);
    EXPECT_EQ(st.phases[2].v_end_mps, V);
    expect_limits_kept(track, st);
    const double h = 0.125;  // as in HoldAtASpeedLimitBelowTheHoldSpeed
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, T), st, h);
    // Hold W - dv on the cap: the power from rest ends at W - dv, the power after the cap from it.
    const PhaseIntegrals I(train);
    auto below = [&](std::vector<Phase>& phases, double dv) {
      const double x_w = I.power(0.0, W - dv).distance_m;
      const double x_b = 2500.0 + I.power(W - dv, V).distance_m;
      phases[0].x_end_m = phases[1].x_start_m = x_w;
      phases[0].v_end_mps = W - dv;
      phases[1].v_start_mps = phases[1].v_end_mps = W - dv;
      phases[2].v_start_mps = W - dv;
      phases[2].x_end_m = phases[3].x_start_m = x_b;
    };
    ASSERT_EQ(st.phases[3].kind, PhaseKind::kHold);
    auto excess = excess_of_perturbed_runs(train, track, w, st, below, {0.01, 0.05});
    EXPECT_GT(excess[0.01], 1e-8 * st.energy);
    EXPECT_GT(excess[0.05], 2.0 * excess[0.01]);
#ifdef TTSEP_GRADED_WITH_REFERENCE
    const reference::ReferenceProblem p = reference_problem(train, track, T);
    const std::vector<double> e = reference_energies(p, {10.0, 20.0, 40.0});
    ASSERT_FALSE(e.empty());
    EXPECT_LT(std::abs(e[2] - st.energy), std::abs(e[1] - st.energy));
    EXPECT_LE(st.energy, e[2] * (1.0 + 1e-9));
    EXPECT_LE(std::abs(e[2] - st.energy), std::abs(e[2] - e[1])) << st.energy << " " << e[2];
    std::cout << "power from rest holding a cap: exact " << st.energy << ", reference K = 10, 20, 40: "
              << e[0] << ", " << e[1] << ", " << e[2] << "\n";
#endif
  }
}

}  // namespace
// A limit just above the answer's hold speed V*, beginning 1 m before the hold resumes after the
// coast across a steep downhill: the run at V* keeps it (the coast is below it there), so the
// answer is the run of the line without it. The search for V brackets V* in 5 % steps from the
// mean speed, and a step above the limit meets a shape not yet solved (the hold at V does not
// resume before the limit): such a step only bounds the bisection (CH_StGallen_Wil with its
// gradients halved was refused so before). Several margins, so that some step lands above.
// The coast after the stretch is above the limit before the limit begins and below it inside:
// the limit is kept (before, the arc's top speed was held against every limit it overlaps).
TEST(GradedTrack, UnsolvedShapeAboveTheAnswersHoldSpeedBoundsTheSearch) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  const Track line = steep_line(-6.0);
  for (double T : {1000.0, 1100.0, 1250.0}) {
    const TimeWindows w = TimeWindows::unconstrained(line.n_sections(), 0.0, T);
    const Strategy free_run = solver.solve(train, line, w);
    ASSERT_TRUE(free_run.ok()) << free_run.message;
    const double V = free_run.hold_speeds_mps[0];
    ASSERT_TRUE(std::isfinite(V));
    // Where the hold resumes after the steep stretch (from 4000 to 6000 m).
    double x_b = std::numeric_limits<double>::quiet_NaN();
    for (size_t k = 1; k < free_run.phases.size(); ++k)
      if (free_run.phases[k].kind == PhaseKind::kHold && free_run.phases[k].x_start_m > 6000.0) {
        x_b = free_run.phases[k].x_start_m;
        break;
      }
    ASSERT_TRUE(std::isfinite(x_b));
    for (double margin : {1e-3, 3e-3, 1e-2, 2e-2}) {
      SCOPED_TRACE("T = " + std::to_string(T) + " s, the limit " + std::to_string(margin) + " above V");
      Track limited = line;
      limited.speed_limits = {{0.0, kInf}, {x_b - 1.0, V * (1.0 + margin)}, {x_b + 2000.0, kInf}};
      const Strategy st = solver.solve(train, limited, w);
      ASSERT_TRUE(st.ok()) << st.message;
      EXPECT_CLOSE(st.energy, free_run.energy, 1e-12);
      EXPECT_CLOSE(st.hold_speeds_mps[0], V, 1e-12);
      expect_matches_forward(train, limited, w, st);
    }
  }
}

// ---- A braking hold at a speed limit on a steep downhill (issue 14) ----
//
// A 30 km line, level but for 2.5 km of -10 per mille from 10 km, with a limit of 24 m/s on the
// whole line: the coast before the downhill would pass 24 m/s on it. The run coasts from the
// hold, reaches W = 24 m/s on the downhill where alpha = 0 and brakes to hold W to the end of
// the stretch (no traction energy), then coasts back to V (T = 1500 s, V < W) or, at T = 1450 s
// (held at the line's cap, V > W), holds W again at once; at T = 1600 s the coast just touches
// W where the downhill ends (a braking hold of zero length; alpha jumps up there). Checked
// against a forward integration (the brake holding W), the limit kept, dJ/dT = -mu against
// central differences, and the IPOPT transcription (where it is built).
Track downhill_under_a_limit() {
  Track t{{0.0, 15000.0, 30000.0}};
  t.gradients = {{0.0, 0.0}, {10000.0, -10.0}, {12500.0, 0.0}};
  t.speed_limits = {{0.0, 24.0}};
  return t;
}

TEST(GradedTrack, BrakingHoldAtASpeedLimitOnASteepDownhill) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  const Track track = downhill_under_a_limit();
  const double W = 24.0;
  struct Case {
    double T;
    bool touch;       // the coast touches W at the stretch's end (no braking hold)
    bool held_at_cap;  // the hold is at W (V > W, the line's cap)
  };
  for (const Case& c : {Case{1450.0, false, true}, Case{1500.0, false, false}, Case{1600.0, true, false}}) {
    SCOPED_TRACE("T = " + std::to_string(c.T) + " s");
    const TimeWindows w = TimeWindows::unconstrained(2, 0.0, c.T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_matches_forward(train, track, w, st);
    const double V = st.hold_speeds_mps[0];
    EXPECT_EQ(V > W, c.held_at_cap) << V;
    // The limit is kept everywhere.
    for (const Phase& ph : st.phases) EXPECT_LE(std::max(ph.v_start_mps, ph.v_end_mps), W * (1.0 + 1e-12));
    // The braking hold: a hold at W on the downhill with no traction, ending at its end, after a
    // coast that reaches W where it begins.
    int brake_hold = -1;
    for (int i = 1; i < static_cast<int>(st.phases.size()); ++i) {
      const Phase& ph = st.phases[i];
      if (ph.kind == PhaseKind::kHold && ph.x_start_m >= 10000.0 && ph.x_end_m <= 12500.0) {
        brake_hold = i;
        break;
      }
    }
    ASSERT_GT(brake_hold, 0);
    const Phase& hb = st.phases[brake_hold];
    const Phase& before = st.phases[brake_hold - 1];
    EXPECT_EQ(hb.v_start_mps, W);
    EXPECT_EQ(hb.energy, 0.0);
    EXPECT_EQ(hb.x_end_m, 12500.0);
    EXPECT_EQ(before.kind, PhaseKind::kCoast);
    EXPECT_EQ(before.x_end_m, hb.x_start_m);
    EXPECT_CLOSE(before.v_end_mps, W, 1e-12);
    if (c.touch) {
      EXPECT_LT(hb.x_end_m - hb.x_start_m, 1e-6);
    } else {
      EXPECT_GT(hb.x_end_m - hb.x_start_m, 100.0);
    }
    // After it: the hold at W at once (held at the cap), or a coast back to V.
    const Phase& after = st.phases[brake_hold + 1];
    EXPECT_EQ(after.x_start_m, 12500.0);
    EXPECT_EQ(after.kind, c.held_at_cap ? PhaseKind::kHold : PhaseKind::kCoast);
    // The brake that holds W on the downhill is within the train's.
    EXPECT_LT(train.gradient_accel_mps2(-10.0) - train.resistance(W), train.brake_mps2);

    // dJ/dT against a central difference (the same shape on both sides). h = 0.1 s: held at
    // the cap, mu moves fast with T (dmu/dT ~ 7e-3 /s), and the difference's h^2 error at 0.5 s
    // is 2e-6 relative (at 0.1 s 1e-7; 0.25, 0.1, 0.02 s converge to mu as h^2).
    const double h = 0.1;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(2, 0.0, c.T), st, h);
    EXPECT_CLOSE(st.d_energy_d_depart, -st.d_energy_d_arrive, 1e-12);

#ifdef TTSEP_GRADED_WITH_REFERENCE
    // The transcription (v <= W at every node) approaches the exact energy from above, within its
    // last mesh step.
    const reference::ReferenceProblem p = reference_problem(train, track, c.T);
    const std::vector<double> e = reference_energies(p, {10.0, 20.0});
    ASSERT_EQ(e.size(), 2u);
    EXPECT_LT(e[1], e[0]);
    EXPECT_LE(st.energy, e[1] * (1.0 + 1e-9));
    EXPECT_LE(e[1] - st.energy, e[0] - e[1]) << st.energy << " " << e[1];
    std::cout << "braking hold at a limit, T = " << c.T << " s: exact " << st.energy
              << ", reference K = 10, 20: " << e[0] << ", " << e[1] << "\n";
#endif
  }
}

// Random steep downhills (6-14 per mille, 1-4 km, at 6-14 km of a 30 km line) under a limit of
// 80-100 km/h on the whole line or on a zone around the downhill, journeys of 1350-1700 s: every
// run is solved or refused by name; a solved one matches its forward integration and keeps the
// limit, and the first few with a hold at the limit on the downhill (a braking hold, or a touch)
// are at or below the transcription within its mesh step (K = 10, 20).
TEST(GradedTrack, BrakingHoldsOnRandomSteepDownhillsUnderLimits) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int solved = 0, braking = 0;
#ifdef TTSEP_GRADED_WITH_REFERENCE
  int referenced = 0;
#endif
  for (int i = 0; i < 16; ++i) {
    const double g = -(6.0 + 8.0 * u(rng)), x0 = 6000.0 + 8000.0 * u(rng), len = 1000.0 + 3000.0 * u(rng);
    const double W = (80.0 + 20.0 * u(rng)) / 3.6, T = 1350.0 + 350.0 * u(rng);
    const bool zone = u(rng) < 0.5;
    Track track{{0.0, 15000.0, 30000.0}};
    track.gradients = {{0.0, 0.0}, {x0, g}, {x0 + len, 0.0}};
    track.speed_limits = zone ? std::vector<SpeedLimitChange>{{0.0, kInf}, {x0 - 3000.0, W}, {x0 + len + 3000.0, kInf}}
                              : std::vector<SpeedLimitChange>{{0.0, W}};
    SCOPED_TRACE("case " + std::to_string(i) + ": " + std::to_string(g) + " per mille from " + std::to_string(x0) +
                 " m over " + std::to_string(len) + " m, W = " + std::to_string(W) + " m/s" + (zone ? " (zone)" : "") +
                 ", T = " + std::to_string(T) + " s");
    const TimeWindows w = TimeWindows::unconstrained(2, 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    if (!st.ok()) {
      EXPECT_EQ(st.status, SolveStatus::kInvalidInput) << st.message;
      EXPECT_TRUE(st.message.rfind("track.", 0) == 0 || st.message.rfind("train.max_speed", 0) == 0) << st.message;
      continue;
    }
    ++solved;
    expect_matches_forward(train, track, w, st);
    bool holds_on_the_downhill = false;
    for (const Phase& ph : st.phases) {
      EXPECT_LE(std::max(ph.v_start_mps, ph.v_end_mps), track.speed_limit_mps_at(ph.x_start_m) * (1.0 + 1e-12));
      if (ph.kind == PhaseKind::kHold && ph.x_start_m >= x0 && ph.x_end_m <= x0 + len && ph.energy == 0.0)
        holds_on_the_downhill = true;
    }
    if (!holds_on_the_downhill) continue;
    ++braking;
#ifdef TTSEP_GRADED_WITH_REFERENCE
    if (referenced >= 3) continue;
    ++referenced;
    const std::vector<double> e = reference_energies(reference_problem(train, track, T), {10.0, 20.0});
    ASSERT_EQ(e.size(), 2u);
    EXPECT_LE(st.energy, e[1] * (1.0 + 1e-9));
    EXPECT_LE(e[1] - st.energy, e[0] - e[1]) << st.energy << " " << e[1];
#endif
  }
#ifdef TTSEP_GRADED_WITH_REFERENCE
  std::cout << "random steep downhills under limits: " << solved << " of 16 solved, " << braking
            << " holding the limit on the downhill, " << referenced << " against the reference\n";
#endif
  EXPECT_GE(solved, 12);
  EXPECT_GE(braking, 4);
}


// A zone W < V with a downhill steep at W inside it: the hold at W is left by a coast
// that dips below W, is back at W on the downhill where alpha = 0 (the braking hold's entry, H
// continuous inside a segment), the brake holds W to the downhill's end, and the hold at W
// resumes (then full power to V after the zone). Forward integration, the limit kept, the shape,
// dJ/dT against central differences, and the transcription within its mesh step.
Track zone_with_a_steep_downhill(double permille) {
  Track t{{0.0, 25000.0, 50000.0}};
  t.gradients = {{0.0, 0.0}, {18500.0, permille}, {20000.0, 0.0}};
  t.speed_limits = {{0.0, kInf}, {14000.0, 20.0}, {22000.0, kInf}};
  return t;
}

TEST(GradedTrack, BrakingHoldInsideAZoneBelowTheHoldSpeed) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  const double W = 20.0;
  for (const double g : {-10.0, -14.0}) {
    for (const double T : {2000.0, 2100.0}) {
      SCOPED_TRACE(std::to_string(g) + " per mille, T = " + std::to_string(T) + " s");
      const Track track = zone_with_a_steep_downhill(g);
      ASSERT_LT(train.resistance(W), train.gradient_accel_mps2(g));  // steep at W
      const TimeWindows w = TimeWindows::unconstrained(2, 0.0, T);
      const Strategy st = solver.solve(train, track, w);
      ASSERT_TRUE(st.ok()) << st.message;
      expect_matches_forward(train, track, w, st);
      const double V = st.hold_speeds_mps[0];
      EXPECT_GT(V, W);
      expect_limits_kept(track, st);
      // hold W (traction) -> coast below W -> braking hold at W from inside the downhill to its
      // end -> hold W (traction) on the level inside the zone.
      const int bh = braking_hold_from(st, 18500.0);
      ASSERT_GT(bh, 1);
      const Phase& hb = st.phases[bh];
      EXPECT_EQ(hb.v_start_mps, W);
      EXPECT_GT(hb.x_start_m, 18500.0);
      EXPECT_EQ(hb.x_end_m, 20000.0);
      int c0 = bh - 1;
      while (c0 > 0 && st.phases[c0 - 1].kind == PhaseKind::kCoast) --c0;
      ASSERT_EQ(st.phases[c0].kind, PhaseKind::kCoast);
      EXPECT_EQ(st.phases[c0].v_start_mps, W);
      EXPECT_GT(st.phases[c0].x_start_m, 14000.0);
      EXPECT_LT(st.phases[c0].x_start_m, 18500.0);
      EXPECT_CLOSE(st.phases[bh - 1].v_end_mps, W, 1e-12);
      double v_min = W;
      for (int i = c0; i < bh; ++i) v_min = std::min(v_min, st.phases[i].v_end_mps);
      EXPECT_LT(v_min, W - 0.01);
      const Phase& held_before = st.phases[c0 - 1];
      EXPECT_EQ(held_before.kind, PhaseKind::kHold);
      EXPECT_EQ(held_before.v_start_mps, W);
      EXPECT_GT(held_before.energy, 0.0);
      const Phase& after = st.phases[bh + 1];
      EXPECT_EQ(after.kind, PhaseKind::kHold);
      EXPECT_EQ(after.v_start_mps, W);
      EXPECT_EQ(after.x_start_m, 20000.0);
      EXPECT_GT(after.energy, 0.0);
      EXPECT_LT(train.gradient_accel_mps2(g) - train.resistance(W), train.brake_mps2);

      // dJ/dT against a central difference.
      const double h = 0.1;
      expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(2, 0.0, T), st, h);
      std::cout << "braking hold inside a zone, " << g << " per mille, T = " << T << " s: exact " << st.energy
                << ", V = " << V << ", coast from " << st.phases[c0].x_start_m << " m, dip to " << v_min
                << " m/s, braking hold from " << hb.x_start_m << " m\n";

#ifdef TTSEP_GRADED_WITH_REFERENCE
      expect_within_reference_mesh(train, track, T, st.energy);
#endif
    }
  }
}

// The power from rest holds a cap W < V on [300, 2500) m; a steep downhill (-6 per mille) begins
// 200 m after it, before the power after the cap reaches V: the coast across the downhill begins
// on that power (alpha = v where it switches, the line through phi_a(v); the costate may jump at
// the cap's end, a limit change) and returns to V after the stretch with alpha = V
// (SE_Vasteras_Kolback's 130 km/h zone before its 1.7-3.1 km downhills with the KISS).
TEST(GradedTrack, CoastAcrossASteepDownhillFromThePowerAfterACap) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  Track track{{0.0, 5000.0, 10000.0, 20000.0}};
  track.gradients = {{0.0, 0.0}, {2700.0, -6.0}, {4200.0, 0.0}};
  track.speed_limits = {{0.0, kInf}, {300.0, 15.0}, {2500.0, kInf}};
  const double W = 15.0;
  for (const double T : {1000.0, 1100.0}) {
    SCOPED_TRACE("T = " + std::to_string(T) + " s");
    const TimeWindows w = TimeWindows::unconstrained(track.n_sections(), 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_matches_forward(train, track, w, st);
    const double V = st.hold_speeds_mps[0];
    ASSERT_GT(V, W + 1.0);
    ASSERT_LT(train.resistance(V), train.gradient_accel_mps2(-6.0));  // steep at V
    expect_limits_kept(track, st);
    // power to W -> hold W to 2500 m -> power below V -> coast across the downhill -> hold V.
    ASSERT_GE(st.phases.size(), 5u);
    EXPECT_EQ(st.phases[0].kind, PhaseKind::kPower);
    EXPECT_EQ(st.phases[0].v_end_mps, W);
    EXPECT_EQ(st.phases[1].kind, PhaseKind::kHold);
    EXPECT_EQ(st.phases[1].v_start_mps, W);
    EXPECT_EQ(st.phases[1].x_end_m, 2500.0);
    int c = 2;
    while (c < static_cast<int>(st.phases.size()) && st.phases[c].kind == PhaseKind::kPower) ++c;
    ASSERT_GT(c, 2);
    ASSERT_LT(c, static_cast<int>(st.phases.size()));
    const Phase& coast = st.phases[c];
    EXPECT_EQ(coast.kind, PhaseKind::kCoast);
    EXPECT_GT(coast.x_start_m, 2500.0);
    EXPECT_LT(coast.x_start_m, 4200.0);
    EXPECT_LT(coast.v_start_mps, V - 0.01);  // no hold at V before the coast
    int h = c;
    while (h < static_cast<int>(st.phases.size()) && st.phases[h].kind == PhaseKind::kCoast) ++h;
    ASSERT_LT(h, static_cast<int>(st.phases.size()));
    EXPECT_EQ(st.phases[h].kind, PhaseKind::kHold);
    EXPECT_EQ(st.phases[h].v_start_mps, V);
    EXPECT_GT(st.phases[h].x_start_m, 4200.0);

    const double dt = 0.1;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, T), st, dt);
    std::cout << "coast from the power after a cap, T = " << T << " s: exact " << st.energy << ", V = " << V
              << ", coast from " << coast.x_start_m << " m at " << coast.v_start_mps << " m/s, hold from "
              << st.phases[h].x_start_m << " m\n";
#ifdef TTSEP_GRADED_WITH_REFERENCE
    expect_within_reference_mesh(train, track, T, st.energy);
#endif
  }
}

// A steep downhill (-10 per mille on [10, 14) km) with a limit drop inside it: 30 m/s before
// 12 km, 24 m/s on [12, 16) km. The coast from the hold at V < 24 m/s is above 24 m/s at 12 km:
// it brakes (from alpha = 0) to 24 m/s exactly at 12 km, the brake holds 24 m/s to the downhill's
// end, and a coast returns to V on the level.
Track downhill_with_a_limit_drop() {
  Track t{{0.0, 15000.0, 30000.0}};
  t.gradients = {{0.0, 0.0}, {10000.0, -10.0}, {14000.0, 0.0}};
  t.speed_limits = {{0.0, 40.0}, {13000.0, 24.0}, {16000.0, 40.0}};
  return t;
}

TEST(GradedTrack, BrakeIntoALimitDropOnASteepDownhill) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  const Track track = downhill_with_a_limit_drop();
  const double W = 24.0, x1 = 13000.0, x_end_steep = 14000.0;
  ASSERT_LT(train.resistance(W), train.gradient_accel_mps2(-10.0));  // steep at W
  struct Case {
    double T;
    bool braked;  // braked into x1 (else below W there: the coast meets W after it, on the downhill)
  };
  for (const Case& c : {Case{1500.0, true}, Case{1700.0, true}, Case{1800.0, true}, Case{2000.0, false}}) {
    SCOPED_TRACE("T = " + std::to_string(c.T) + " s");
    const TimeWindows w = TimeWindows::unconstrained(2, 0.0, c.T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_matches_forward(train, track, w, st);
    const double V = st.hold_speeds_mps[0];
    EXPECT_LT(V, W);
    // Every limit kept (each arc is monotone in speed on its segment, and the ones that cross x1
    // end there).
    expect_limits_kept(track, st);
    // hold V -> coast (before the downhill) -> [brake from inside the downhill to W exactly at
    // x1] -> braking hold at W to the downhill's end -> coast back to V -> hold V.
    const int bh = braking_hold_from(st, 10000.0);
    ASSERT_GT(bh, 1);
    const Phase& hb = st.phases[bh];
    EXPECT_EQ(hb.v_start_mps, W);
    EXPECT_EQ(hb.x_end_m, x_end_steep);
    int c0 = bh - 1;
    if (c.braked) {
      EXPECT_EQ(hb.x_start_m, x1);
      const Phase& br = st.phases[bh - 1];
      ASSERT_EQ(br.kind, PhaseKind::kBrake);
      EXPECT_EQ(br.x_end_m, x1);
      EXPECT_EQ(br.v_end_mps, W);
      EXPECT_GT(br.v_start_mps, W);
      EXPECT_GT(br.x_start_m, 10000.0);
      c0 = bh - 2;
    } else {
      EXPECT_GT(hb.x_start_m, x1);
      EXPECT_CLOSE(st.phases[bh - 1].v_end_mps, W, 1e-12);
    }
    while (c0 > 0 && st.phases[c0 - 1].kind == PhaseKind::kCoast) --c0;
    ASSERT_EQ(st.phases[c0].kind, PhaseKind::kCoast);
    EXPECT_EQ(st.phases[c0].v_start_mps, V);
    EXPECT_LT(st.phases[c0].x_start_m, 10000.0);
    ASSERT_EQ(st.phases[c0 - 1].kind, PhaseKind::kHold);
    EXPECT_EQ(st.phases[c0 - 1].v_start_mps, V);
    const Phase& after = st.phases[bh + 1];
    EXPECT_EQ(after.kind, PhaseKind::kCoast);
    EXPECT_EQ(after.x_start_m, x_end_steep);
    EXPECT_EQ(after.v_start_mps, W);
    EXPECT_LT(train.gradient_accel_mps2(-10.0) - train.resistance(W), train.brake_mps2);

    // dJ/dT against a central difference (the same shape on both sides).
    const double h = 0.1;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(2, 0.0, c.T), st, h);
    EXPECT_CLOSE(st.d_energy_d_depart, -st.d_energy_d_arrive, 1e-12);
    std::cout << "brake into a limit drop, T = " << c.T << " s: exact " << st.energy << ", V = " << V
              << ", coast from " << st.phases[c0].x_start_m << " m, "
              << (c.braked ? "brake from " + std::to_string(st.phases[bh - 1].x_start_m) + " m at " +
                                 std::to_string(st.phases[bh - 1].v_start_mps) + " m/s"
                           : "W from below at " + std::to_string(hb.x_start_m) + " m")
              << "\n";

#ifdef TTSEP_GRADED_WITH_REFERENCE
    // The transcription (v <= W(x) at every node) approaches the exact energy from above, within
    // its last mesh step.
    expect_within_reference_mesh(train, track, c.T, st.energy);
#endif
  }
}

// SE_Vasteras_Kolback (TTOBench, data/ttobench/tracks/SE_Vasteras_Kolback.json as `ttsep import
// ttobench --block-length 1750` reads it) with the VIRM6 at 1.2 x its fastest run: the power from
// rest reaches V on the -10.8 to -16.7 per mille stretch from 1.7 km, so the coast across it
// begins on the power (alpha = v there). The coast from the power's end would still be above V
// where the 10.7 per mille uphill at 3.35 km begins (steep at V) and reach V on it, where the hold
// cannot resume; the one that returns to V before it begins earlier, slower: the bracket for x_a
// starts where the residual is defined, back from the power's end. The hold resumes on the level
// before the uphill, and full power crosses the uphill (below V on it) back to V, as the
// reference's profile does (power to 33.8 m/s at 2.63 km, coast to 3.3 km, power to 4.1 km).
TEST(GradedTrack, PowerFromRestCoastsAcrossASteepDownhillBeforeASteepUphill) {
  const SingleTrainSolver solver;
  const double m = 391000.0 * 1.06;
  Train train{2157e3 / m, 0.66, 5854.0 / m, 74.16 / m, 12.96 / m};
  train.force_limit_mps2 = 213.9e3 / m;
  train.max_speed_mps = 140.0 / 3.6;
  train.rotating_mass_factor = 0.06;
  train.mass_kg = 391000.0;
  Track track;
  for (int j = 0; j <= 12; ++j) track.signals_m.push_back(19305.4 * j / 12.0);
  track.gradients = {{0.0, 10.8}, {205.4, 9.4}, {679.3, 9.8}, {868.9, -1.2}, {1169.0, -2.6}, {1453.4, -4.1}, {1722.0, -10.8}, {1927.3, -8.4}, {2148.5, -10.4}, {2970.0, -16.7}, {3080.6, 0.0}, {3349.1, 10.7}, {4107.4, 1.6}, {4344.4, -1.2}, {4644.5, -2.4}, {5102.7, -2.0}, {5829.4, -2.6}, {6255.9, 0.0}, {6840.4, -8.7}, {7393.4, -3.1}, {7630.3, -6.7}, {7851.5, 0.0}, {8167.5, -3.3}, {8720.4, -1.9}, {9494.5, -0.7}, {10015.8, 0.0}, {10742.5, 2.5}, {11042.7, -0.9}, {11469.2, -3.9}, {11658.8, -12.5}, {12164.3, -2.6}, {12306.5, -11.7}, {12590.8, 0.0}, {12954.2, 8.4}, {13349.1, 3.3}, {13459.7, 8.7}, {14739.3, 0.0}, {15418.6, 0.7}, {15924.2, -3.2}, {16508.7, 1.6}, {16745.7, 4.3}, {17172.2, 1.6}, {17409.2, 10.4}, {17835.7, 3.9}, {18025.3, 3.2}, {18720.4, 2.5}};
  track.speed_limits = {{0.0, 160.0 / 3.6},     {363.1, 130.0 / 3.6},   {1326.0, 195.0 / 3.6},
                        {15311.8, 200.0 / 3.6}, {16890.3, 160.0 / 3.6}, {18926.6, 110.0 / 3.6}};
  const double T = 716.0565005928412;
  const TimeWindows w = TimeWindows::unconstrained(track.n_sections(), 0.0, T);
  const Strategy st = solver.solve(train, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  expect_matches_forward(train, track, w, st);
  const double V = st.hold_speeds_mps[0];
  ASSERT_LT(train.resistance(V), train.gradient_accel_mps2(-10.4));  // steep downhill at V
  ASSERT_GE(train.phi(V) - train.gradient_accel_mps2(10.7) * V, train.power_w_per_kg);  // steep uphill
  expect_limits_kept(track, st);
  // power from rest -> coast from the power on the downhill -> V on the level at 3.08-3.35 km ->
  // hold -> full power across the uphill (below V on it) -> V after 4.1 km -> hold V.
  int c = 0;
  while (c < static_cast<int>(st.phases.size()) && st.phases[c].kind == PhaseKind::kPower) ++c;
  ASSERT_LT(c, static_cast<int>(st.phases.size()));
  EXPECT_EQ(st.phases[c].kind, PhaseKind::kCoast);
  EXPECT_LT(st.phases[c].v_start_mps, V);
  EXPECT_GT(st.phases[c].x_start_m, 1722.0);
  EXPECT_LT(st.phases[c].x_start_m, 3080.6);
  int h = c;
  double v_top = 0.0;
  while (h < static_cast<int>(st.phases.size()) && st.phases[h].kind == PhaseKind::kCoast)
    v_top = std::max(v_top, st.phases[h++].v_end_mps);
  EXPECT_GT(v_top, V + 0.1);
  ASSERT_LT(h + 1, static_cast<int>(st.phases.size()));
  EXPECT_EQ(st.phases[h].kind, PhaseKind::kHold);
  EXPECT_EQ(st.phases[h].v_start_mps, V);
  EXPECT_GT(st.phases[h].x_start_m, 3080.6);
  EXPECT_LT(st.phases[h].x_end_m, 3349.1);
  int p = h + 1;
  EXPECT_EQ(st.phases[p].kind, PhaseKind::kPower);
  EXPECT_LT(st.phases[p].x_start_m, 3349.1);
  double v_min = V;
  while (p < static_cast<int>(st.phases.size()) && st.phases[p].kind == PhaseKind::kPower)
    v_min = std::min(v_min, st.phases[p++].v_end_mps);
  EXPECT_LT(v_min, V - 0.01);
  ASSERT_LT(p, static_cast<int>(st.phases.size()));
  EXPECT_EQ(st.phases[p].kind, PhaseKind::kHold);
  EXPECT_EQ(st.phases[p].v_start_mps, V);
  EXPECT_GT(st.phases[p].x_start_m, 4107.4);

  // dJ/dT by a central difference (the shape holds for about a second of T either side; further
  // out the runs near it are refused by name, not yet solved).
  const double dt = 0.1;
  expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, T), st, dt);
  std::cout << "power from rest, coast across the downhill, power up the uphill: exact " << st.energy
            << ", V = " << V << ", coast from " << st.phases[c].x_start_m << " m, hold from "
            << st.phases[h].x_start_m << " m, up to " << v_top << ", down to " << v_min << " m/s\n";
#ifdef TTSEP_GRADED_WITH_REFERENCE
  expect_within_reference_mesh(train, track, T, st.energy);
#endif
}

// Two steep downhills too close for the hold to resume between them (-10 per mille on [8, 9) km
// and [9.6, 13.6) km, level between) with the limit drop from 40 to 24 m/s at 12.6 km on the
// second: one coast from before the first, braked into the drop.
Track two_downhills_with_a_limit_drop() {
  Track t{{0.0, 15000.0, 30000.0}};
  t.gradients = {{0.0, 0.0}, {8000.0, -10.0}, {9000.0, 0.0}, {9600.0, -10.0}, {13600.0, 0.0}};
  t.speed_limits = {{0.0, 40.0}, {12600.0, 24.0}, {16000.0, 40.0}};
  return t;
}

TEST(GradedTrack, OneCoastAcrossTwoSteepDownhillsBrakedIntoALimitDrop) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  const Track track = two_downhills_with_a_limit_drop();
  const double W = 24.0, x1 = 12600.0;
  for (const double T : {1500.0, 1600.0, 1700.0}) {
    SCOPED_TRACE("T = " + std::to_string(T) + " s");
    const TimeWindows w = TimeWindows::unconstrained(2, 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_matches_forward(train, track, w, st);
    const double V = st.hold_speeds_mps[0];
    EXPECT_LT(V, W);
    expect_limits_kept(track, st);
    // hold V -> one coast from before the first downhill across the gap (below V) and on the
    // second -> brake to W exactly at x1 -> braking hold to 13.6 km -> coast back to V.
    int br = -1;
    for (int i = 1; i < static_cast<int>(st.phases.size()); ++i)
      if (st.phases[i].kind == PhaseKind::kBrake && st.phases[i].x_end_m == x1) br = i;
    ASSERT_GT(br, 1);
    EXPECT_EQ(st.phases[br].v_end_mps, W);
    int c0 = br;
    while (c0 > 0 && st.phases[c0 - 1].kind == PhaseKind::kCoast) --c0;
    EXPECT_LT(st.phases[c0].x_start_m, 8000.0);
    EXPECT_EQ(st.phases[c0].v_start_mps, V);
    EXPECT_EQ(st.phases[c0 - 1].kind, PhaseKind::kHold);
    double v_gap = 0.0;
    for (int i = c0; i < br; ++i)
      if (st.phases[i].x_start_m == 9000.0) v_gap = st.phases[i].v_start_mps;
    EXPECT_GT(v_gap, 0.0);
    EXPECT_LT(v_gap, V);  // the coast dips below V between the downhills: no hold there
    const Phase& hb = st.phases[br + 1];
    EXPECT_EQ(hb.kind, PhaseKind::kHold);
    EXPECT_EQ(hb.energy, 0.0);
    EXPECT_EQ(hb.x_start_m, x1);
    EXPECT_EQ(hb.x_end_m, 13600.0);
    EXPECT_EQ(st.phases[br + 2].kind, PhaseKind::kCoast);

    const double h = 0.1;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(2, 0.0, T), st, h);
    std::cout << "one coast across two downhills braked into a limit drop, T = " << T << " s: exact " << st.energy
              << ", V = " << V << ", coast from " << st.phases[c0].x_start_m << " m, " << v_gap
              << " m/s at 9 km, brake from " << st.phases[br].x_start_m << " m\n";

#ifdef TTSEP_GRADED_WITH_REFERENCE
    expect_within_reference_mesh(train, track, T, st.energy);
#endif
  }
}

// TTOBench's CH_Stadler_KISS_SBB (data/ttobench/trains/CH_Stadler_KISS_SBB.json as `ttsep import
// ttobench` reads it: 297 t, rho = 0.1, 6 MW, 400 kN, brake 1.1 m/s^2, the Davis terms with r2
// halved), per unit effective mass.
Train ttobench_kiss() {
  const double m = 297000.0 * 1.1;
  Train train{6e6 / m, 1.1, 5672.025 / m, 91.61829 / m, 7.8475392 / m};
  train.force_limit_mps2 = 4e5 / m;
  train.max_speed_mps = 160.0 / 3.6;
  train.rotating_mass_factor = 0.1;
  train.mass_kg = 297000.0;
  return train;
}

// Every limit kept on graded track: each phase lies on one segment (one gradient) and its speed
// is monotone, so its highest speed on each limit's stretch is at an end of the part inside it;
// where a phase crosses a limit change, its speed there from the closed forms of its gradient (the
// distance of a power, coast or brake arc is monotone in its end speed: bisection). A power arc
// at the force limit (below P / F) is held to its top speed.
void expect_keeps_the_limits_on_grades(const Train& train, const Track& track, const Strategy& st) {
  for (const Phase& ph : st.phases) {
    const double a = train.gradient_accel_mps2(track.permille_at(ph.x_start_m));
    const PhaseIntegrals I = PhaseIntegrals::on_gradient(train, a);
    const bool force = ph.kind == PhaseKind::kPower &&
                       std::min(ph.v_start_mps, ph.v_end_mps) < train.power_w_per_kg / train.force_limit_mps2;
    auto speed_at = [&](double x) {
      if (ph.kind == PhaseKind::kHold) return ph.v_start_mps;
      if (force) return std::max(ph.v_start_mps, ph.v_end_mps);
      auto dist = [&](double v) {
        return ph.kind == PhaseKind::kPower ? I.power(ph.v_start_mps, v).distance_m
               : ph.kind == PhaseKind::kCoast ? I.coast(ph.v_start_mps, v).distance_m
                                              : I.brake(ph.v_start_mps, v).distance_m;
      };
      double lo = std::min(ph.v_start_mps, ph.v_end_mps), hi = std::max(ph.v_start_mps, ph.v_end_mps);
      const bool rising = ph.v_end_mps > ph.v_start_mps;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((dist(mid) < x - ph.x_start_m) == rising ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    };
    std::vector<double> cuts = {ph.x_start_m};
    for (const SpeedLimitChange& c : track.speed_limits)
      if (c.start_m > ph.x_start_m && c.start_m < ph.x_end_m) cuts.push_back(c.start_m);
    cuts.push_back(ph.x_end_m);
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double v0 = i == 0 ? ph.v_start_mps : speed_at(cuts[i]);
      const double v1 = i + 2 == cuts.size() ? ph.v_end_mps : speed_at(cuts[i + 1]);
      const double cap = std::min(train.max_speed_mps, track.speed_limit_mps_at(0.5 * (cuts[i] + cuts[i + 1])));
      EXPECT_LE(std::max(v0, v1), cap * (1.0 + 1e-12)) << to_string(ph.kind) << " from x = " << ph.x_start_m;
    }
  }
}

// CH_Fribourg_Bern (data/ttobench/tracks/CH_Fribourg_Bern.json as `ttsep import ttobench
// --block-length 1750` writes it: 31.2 km, 116 gradient rows, 17 limits; signals every 1735.6 m).
Track ch_fribourg_bern() {
  Track t;
  for (int j = 0; j <= 18; ++j) t.signals_m.push_back(31240.7 * j / 18.0);
  t.signals_m.back() = 31240.7;
  t.gradients = {{0, -2.4}, {222.7, -16.9}, {381.8, -13.5}, {540.8, -10.1}, {699.9, -13.5}, {859, -11.3}, {1049.8, -12.1}, {1272.5, -12.7}, {1527, -12.1}, {1749.7, -9.7}, {1972.4, -12.1}, {2195.1, -10.6}, {2449.6, -11.3}, {2640.5, -2.4}, {2863.2, 0}, {3165.4, -5.3}, {3467.6, 0}, {3785.8, -0.6}, {4708.4, -2.8}, {5090.1, -3.8}, {5376.4, 1.7}, {5694.6, 0}, {6044.5, 1.7}, {6362.7, 6.8}, {6680.8, -1.5}, {7030.7, 1.1}, {7507.9, 1.5}, {7857.9, 3.1}, {8207.8, 5.6}, {8494.2, 4.2}, {8875.9, 4.6}, {9225.9, 3.8}, {9512.2, 4.8}, {9734.9, -2.8}, {9925.8, -11.3}, {10116.6, -8.5}, {10530.2, -11.8}, {10689.3, 0}, {10912, 8.5}, {11166.5, 7.2}, {11389.2, 11.3}, {11580.1, 6.8}, {11739.1, 0}, {11930, 2.8}, {12120.9, 6.8}, {12279.9, -7.2}, {12502.6, -11.3}, {12693.5, -8.5}, {12948, -7.2}, {13170.7, -12.7}, {13298, -8.5}, {13488.9, -11.3}, {13679.7, -9.7}, {13902.4, -8.5}, {14156.9, -14.5}, {14379.6, -8.5}, {14888.6, -14.1}, {15079.5, -9.2}, {15429.5, -7.5}, {15715.8, -14.5}, {15938.5, -6.8}, {16097.6, -11.3}, {16288.4, -13.5}, {16447.5, -7.2}, {16670.2, -8.5}, {16861.1, -11.3}, {17052, -13.5}, {17211, -11.3}, {17401.9, -7.2}, {17624.6, -10.1}, {17783.7, -8.5}, {17974.5, -0.5}, {18547.2, 11.8}, {18706.2, 8.5}, {18928.9, 10}, {19278.9, 8.5}, {19469.8, 10.8}, {19819.7, 11.3}, {20010.6, 10.6}, {20265.1, 7.2}, {20487.8, 9.7}, {20710.5, 8.5}, {20901.4, 14.1}, {21092.2, 8.5}, {21283.1, 14.1}, {21474, 8.5}, {21664.9, 10.1}, {21824, 6.8}, {21983, -2.8}, {22364.8, -8.5}, {22555.7, -10.2}, {22714.7, -10.1}, {22873.8, -9.7}, {23319.2, -8.5}, {23573.7, -5.6}, {24337.2, -2.6}, {24750.8, -0.6}, {25673.4, -2.1}, {25927.9, -5.6}, {26214.2, -6.3}, {26468.7, -6.8}, {26627.8, 0}, {26786.8, -8.5}, {26977.7, -1.2}, {27423.1, -1.9}, {27709.4, -10.1}, {27868.5, -9.7}, {28091.2, -11.3}, {28472.9, -10.1}, {28632, -0.9}, {29236.5, -2.4}, {29459.2, -9.7}, {29904.6, -13.5}, {30063.6, -3.4}, {30222.7, -8.5}, {30540.8, 0}};
  t.speed_limits = {{0, 95 / 3.6}, {413.6, 110 / 3.6}, {5790.1, 100 / 3.6}, {6140, 95 / 3.6}, {6426.3, 110 / 3.6}, {7667.1, 105 / 3.6}, {8080.6, 110 / 3.6}, {11834.6, 100 / 3.6}, {12486.8, 105 / 3.6}, {15493.2, 95 / 3.6}, {17879.2, 110 / 3.6}, {19851.6, 100 / 3.6}, {21219.6, 110 / 3.6}, {21569.5, 140 / 3.6}, {28441.2, 90 / 3.6}, {28886.6, 80 / 3.6}, {30286.4, 40 / 3.6}};
  return t;
}

// The KISS on CH_Fribourg_Bern at 1.3 times its fastest run (the acceptance case of issue 14):
// the power from rest switches to a coast under the 95 km/h limit of the first 414 m (the power
// would pass it on the -16.9 per mille downhill); the coast from the hold at V ~ 27 m/s at ~7 km
// across the downhills and the uphill between them enters the 95 km/h zone of [15.5, 17.9) km
// below the limit, meets it on the downhill inside (alpha = 0 there), the brake holds it to the
// zone's end and full power (then a coast on the downhill) takes the train back to V; the final
// coast meets the 80 km/h limit on the downhill before x_n, the brake holds it to the end of the
// stretch steep at it, a coast and full brake reach 40 km/h exactly where that limit begins, the
// brake holds it on the downhill there, and a coast and brake stop the train at x_n. Forward
// integration, every limit kept, the shape, dJ/dT against central differences, and the
// transcription at K = 10, 20 within its last mesh step.
TEST(GradedTrack, CoastIntoAZoneBelowTheHoldSpeedAndAFinalCoastIntoLimits) {
  const SingleTrainSolver solver;
  const Train train = ttobench_kiss();
  const Track track = ch_fribourg_bern();
  const FastestRun fr = fastest_run(PhaseIntegrals(train), track);
  ASSERT_TRUE(fr.ok()) << fr.message;
  const double T = 1.3 * fr.journey_time_s();
  const TimeWindows w = TimeWindows::unconstrained(track.n_sections(), 0.0, T);
  const Strategy st = solver.solve(train, track, w);
  ASSERT_TRUE(st.ok()) << st.message;
  expect_matches_forward(train, track, w, st);
  expect_keeps_the_limits_on_grades(train, track, st);
  const double V = st.hold_speeds_mps[0];
  const double W95 = 95.0 / 3.6, W80 = 80.0 / 3.6, W40 = 40.0 / 3.6;
  EXPECT_GT(V, W95);
  auto braking_hold = [&](double x0, double x1) {
    for (int i = 0; i < static_cast<int>(st.phases.size()); ++i) {
      const Phase& ph = st.phases[i];
      if (ph.kind == PhaseKind::kHold && ph.energy == 0.0 && ph.x_start_m >= x0 && ph.x_start_m < x1) return i;
    }
    return -1;
  };
  // The start: power, then a coast from before 413.6 m (the power - coast switch).
  ASSERT_EQ(st.phases[0].kind, PhaseKind::kPower);
  int c_start = 0;
  while (st.phases[c_start].kind == PhaseKind::kPower) ++c_start;
  EXPECT_EQ(st.phases[c_start].kind, PhaseKind::kCoast);
  EXPECT_LT(st.phases[c_start].x_start_m, 413.6);
  // The zone: a braking hold at 95 km/h from inside it to its end, after one coast from a hold at
  // V before 8 km, and full power from the zone's end.
  const int bz = braking_hold(15493.2, 17879.2);
  ASSERT_GT(bz, 0);
  EXPECT_EQ(st.phases[bz].v_start_mps, W95);
  int last_bz = bz;
  while (st.phases[last_bz + 1].kind == PhaseKind::kHold && st.phases[last_bz + 1].energy == 0.0) ++last_bz;
  EXPECT_EQ(st.phases[last_bz].x_end_m, 17879.2);
  EXPECT_EQ(st.phases[last_bz + 1].kind, PhaseKind::kPower);
  int c0 = bz - 1;
  while (c0 > 0 && st.phases[c0 - 1].kind == PhaseKind::kCoast) --c0;
  EXPECT_EQ(st.phases[c0 - 1].kind, PhaseKind::kHold);
  EXPECT_EQ(st.phases[c0].v_start_mps, V);
  EXPECT_LT(st.phases[c0].x_start_m, 8000.0);
  EXPECT_CLOSE(st.phases[bz - 1].v_end_mps, W95, 1e-12);
  // The end: braking holds at 80 km/h and at 40 km/h (from where that limit begins), then coast
  // and brake.
  const int b80 = braking_hold(28886.6, 30286.4), b40 = braking_hold(30286.4, 31240.7);
  ASSERT_GT(b80, 0);
  ASSERT_GT(b40, b80);
  EXPECT_EQ(st.phases[b80].v_start_mps, W80);
  EXPECT_EQ(st.phases[b40].v_start_mps, W40);
  EXPECT_EQ(st.phases[b40].x_start_m, 30286.4);
  EXPECT_EQ(st.phases[b40 - 1].kind, PhaseKind::kBrake);
  EXPECT_CLOSE(st.phases[b40 - 1].v_end_mps, W40, 1e-12);
  EXPECT_EQ(st.phases.back().kind, PhaseKind::kBrake);
  for (int i = b80; i < static_cast<int>(st.phases.size()); ++i) EXPECT_NE(st.phases[i].kind, PhaseKind::kPower);

  // dJ/dT against a central difference (the same shape on both sides).
  const double h = 0.1;
  expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(track.n_sections(), 0.0, T), st, h);
  EXPECT_CLOSE(st.d_energy_d_depart, -st.d_energy_d_arrive, 1e-12);
  std::cout << "CH_Fribourg_Bern, KISS, T = " << T << " s: exact " << st.energy << " J/kg, V = " << V
            << ", coast into the zone from " << st.phases[c0].x_start_m << " m, braking hold from "
            << st.phases[bz].x_start_m << " m\n";
#ifdef TTSEP_GRADED_WITH_REFERENCE
  expect_within_reference_mesh(train, track, T, st.energy);
#endif
}

// A run too slow for the journey that passes a limit over a downhill steep at it no longer refuses
// the journey at once (the seed train with a maximum speed of 24 m/s, 20 km, 3 km of -10 per mille
// from 7 km; refused so before): the answer's run holds the limit there by the brake (the coast
// before the downhill reaches 24 m/s on it where alpha = 0, the brake holds it to the downhill's
// end, a coast back to V; at T = 1100 s that coast begins on the power from rest). Forward
// integration, the limit kept, the shape, dJ/dT against central differences, and the
// transcription at K = 10, 20 within its last mesh step.
TEST(GradedTrack, SlowRunPassingALimitOverASteepDownhillDoesNotRefuseTheJourney) {
  const SingleTrainSolver solver;
  Train train = seed_train();
  train.max_speed_mps = 24.0;
  Track track{{0.0, 10000.0, 20000.0}};
  track.gradients = {{0.0, 0.0}, {7000.0, -10.0}, {10000.0, 0.0}};
  ASSERT_LT(train.resistance(24.0), train.gradient_accel_mps2(-10.0));  // steep at the limit
  for (const double T : {1100.0, 1150.0}) {
    SCOPED_TRACE("T = " + std::to_string(T) + " s");
    const TimeWindows w = TimeWindows::unconstrained(2, 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_matches_forward(train, track, w, st);
    expect_keeps_the_limits_on_grades(train, track, st);
    int bh = -1;
    for (int i = 0; i < static_cast<int>(st.phases.size()); ++i)
      if (st.phases[i].kind == PhaseKind::kHold && st.phases[i].energy == 0.0) bh = bh < 0 ? i : bh;
    ASSERT_GT(bh, 0);
    const Phase& hb = st.phases[bh];
    EXPECT_EQ(hb.v_start_mps, 24.0);
    EXPECT_GT(hb.x_start_m, 7000.0);
    EXPECT_EQ(hb.x_end_m, 10000.0);
    int c0 = bh - 1;
    while (c0 > 0 && st.phases[c0 - 1].kind == PhaseKind::kCoast) --c0;
    EXPECT_LT(st.phases[c0].x_start_m, 7000.0);
    EXPECT_CLOSE(st.phases[bh - 1].v_end_mps, 24.0, 1e-12);
    // After it: a coast back to V, the hold at V, the final coast and brake.
    const double V = st.hold_speeds_mps[0];
    ASSERT_EQ(st.phases.size(), static_cast<size_t>(bh + 5));
    EXPECT_EQ(st.phases[bh + 1].kind, PhaseKind::kCoast);
    EXPECT_EQ(st.phases[bh + 1].v_end_mps, V);
    EXPECT_EQ(st.phases[bh + 2].kind, PhaseKind::kHold);
    EXPECT_EQ(st.phases[bh + 2].v_start_mps, V);
    EXPECT_EQ(st.phases[bh + 3].kind, PhaseKind::kCoast);
    EXPECT_EQ(st.phases[bh + 4].kind, PhaseKind::kBrake);
    const double h = 0.1;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(2, 0.0, T), st, h);
    std::cout << "a limit over a steep downhill, T = " << T << " s: exact " << st.energy << ", V = " << st.hold_speeds_mps[0]
              << ", coast from " << st.phases[c0].x_start_m << " m, braking hold from " << hb.x_start_m << " m\n";
#ifdef TTSEP_GRADED_WITH_REFERENCE
    expect_within_reference_mesh(train, track, T, st.energy);
#endif
  }
}

// The final coast into limits on a synthetic line (the seed train, 20 km): a 20 m/s zone from
// 15 km over 2 km of -10 per mille from 16 km, and 12 m/s on the last 1.5 km, which begins on
// 600 m of -10 per mille from 18.4 km. The final coast from the hold at V enters the zone below
// 20 m/s and meets it on the downhill where alpha = 0, the brake holds it to the downhill's end,
// a coast and full brake (alpha = 0 at the switch) reach 12 m/s exactly where that limit begins,
// the brake holds it to the second downhill's end, and a coast and brake stop the train at x_n.
// Forward integration, the limits kept, the shape, dJ/dT against central differences, and the
// transcription at K = 10, 20 within its last mesh step. (At T = 950 s the same shape has alpha < 0
// after the second braking hold: the certificate refuses it, eta outside [-1, 0].)
TEST(GradedTrack, FinalCoastIntoLimitsOnASyntheticLine) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  Track track{{0.0, 10000.0, 20000.0}};
  track.gradients = {{0.0, 0.0}, {16000.0, -10.0}, {18000.0, 0.0}, {18400.0, -10.0}, {19000.0, 0.0}};
  track.speed_limits = {{0.0, kInf}, {15000.0, 20.0}, {18500.0, 12.0}};
  ASSERT_LT(train.resistance(20.0), train.gradient_accel_mps2(-10.0));  // steep at both limits
  for (const double T : {1100.0, 1200.0}) {
    SCOPED_TRACE("T = " + std::to_string(T) + " s");
    const TimeWindows w = TimeWindows::unconstrained(2, 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_matches_forward(train, track, w, st);
    expect_keeps_the_limits_on_grades(train, track, st);
    const double V = st.hold_speeds_mps[0];  // above 20 m/s at T = 1100 s, below at 1200 s
    std::vector<int> holds;
    for (int i = 0; i < static_cast<int>(st.phases.size()); ++i)
      if (st.phases[i].kind == PhaseKind::kHold && st.phases[i].energy == 0.0) holds.push_back(i);
    ASSERT_EQ(holds.size(), 2u);
    const Phase &h20 = st.phases[holds[0]], &h12 = st.phases[holds[1]];
    EXPECT_EQ(h20.v_start_mps, 20.0);
    EXPECT_GT(h20.x_start_m, 16000.0);
    EXPECT_EQ(h20.x_end_m, 18000.0);
    EXPECT_EQ(st.phases[holds[0] - 1].kind, PhaseKind::kCoast);
    EXPECT_CLOSE(st.phases[holds[0] - 1].v_end_mps, 20.0, 1e-12);
    EXPECT_EQ(h12.v_start_mps, 12.0);
    EXPECT_EQ(h12.x_start_m, 18500.0);
    EXPECT_EQ(h12.x_end_m, 19000.0);
    EXPECT_EQ(st.phases[holds[1] - 1].kind, PhaseKind::kBrake);
    EXPECT_CLOSE(st.phases[holds[1] - 1].v_end_mps, 12.0, 1e-12);
    // One final coast from the hold at V (before the zone) to the first braking hold; no power
    // after it; the train stops by the brake.
    int c0 = holds[0] - 1;
    while (c0 > 0 && st.phases[c0 - 1].kind == PhaseKind::kCoast) --c0;
    EXPECT_EQ(st.phases[c0 - 1].kind, PhaseKind::kHold);
    EXPECT_EQ(st.phases[c0].v_start_mps, V);
    EXPECT_LT(st.phases[c0].x_start_m, 15000.0);
    for (int i = c0; i < static_cast<int>(st.phases.size()); ++i) {
      EXPECT_NE(st.phases[i].kind, PhaseKind::kPower);
      if (i != holds[0] && i != holds[1]) {
        EXPECT_NE(st.phases[i].kind, PhaseKind::kHold);
      }
    }
    EXPECT_EQ(st.phases.back().kind, PhaseKind::kBrake);
    const double h = 0.1;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(2, 0.0, T), st, h);
    std::cout << "final coast into limits, T = " << T << " s: exact " << st.energy << ", V = " << V
              << ", coast from " << st.phases[c0].x_start_m << " m, braking holds from " << h20.x_start_m << " and "
              << h12.x_start_m << " m\n";
#ifdef TTSEP_GRADED_WITH_REFERENCE
    expect_within_reference_mesh(train, track, T, st.energy);
#endif
  }
}

// A coast into a zone below the hold speed on a synthetic line (the seed train, 30 km): 2 km of
// +5 per mille from 8 km, then 4 km of -10 per mille, and an 18 m/s zone on [10.5, 13) km. The
// hold at V cannot reach the zone (the coast before the downhill passes its start); the coast from
// the hold at V before the uphill enters the zone below 18 m/s, meets the limit on the downhill
// where alpha = 0, the brake holds it to the zone's end, and full power takes the train back to V:
// at T = 1350 s to V on the level after the downhill, at 1450 s to x_s on the downhill and a coast
// from there above V and back (alpha = v at the switch). Forward integration, the limit kept, the
// shape, dJ/dT against central differences, and the transcription at K = 10, 20 within its last
// mesh step.
TEST(GradedTrack, CoastIntoAZoneBelowTheHoldSpeedOnASyntheticLine) {
  const SingleTrainSolver solver;
  const Train train = seed_train();
  Track track{{0.0, 10000.0, 20000.0, 30000.0}};
  track.gradients = {{0.0, 0.0}, {8000.0, 5.0}, {10000.0, -10.0}, {14000.0, 0.0}};
  track.speed_limits = {{0.0, kInf}, {10500.0, 18.0}, {13000.0, kInf}};
  ASSERT_LT(train.resistance(18.0), train.gradient_accel_mps2(-10.0));  // steep at the limit
  for (const double T : {1350.0, 1450.0}) {
    SCOPED_TRACE("T = " + std::to_string(T) + " s");
    const TimeWindows w = TimeWindows::unconstrained(3, 0.0, T);
    const Strategy st = solver.solve(train, track, w);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_matches_forward(train, track, w, st);
    expect_keeps_the_limits_on_grades(train, track, st);
    const double V = st.hold_speeds_mps[0];
    EXPECT_GT(V, 18.0);
    int bh = -1;
    for (int i = 0; i < static_cast<int>(st.phases.size()); ++i)
      if (st.phases[i].kind == PhaseKind::kHold && st.phases[i].energy == 0.0) {
        ASSERT_LT(bh, 0);
        bh = i;
      }
    ASSERT_GT(bh, 1);
    const Phase& hb = st.phases[bh];
    EXPECT_EQ(hb.v_start_mps, 18.0);
    EXPECT_GT(hb.x_start_m, 10500.0);
    EXPECT_EQ(hb.x_end_m, 13000.0);
    int c0 = bh - 1;
    while (c0 > 0 && st.phases[c0 - 1].kind == PhaseKind::kCoast) --c0;
    EXPECT_EQ(st.phases[c0 - 1].kind, PhaseKind::kHold);
    EXPECT_EQ(st.phases[c0].v_start_mps, V);
    EXPECT_LT(st.phases[c0].x_start_m, 8000.0);
    EXPECT_CLOSE(st.phases[bh - 1].v_end_mps, 18.0, 1e-12);
    double v_min = V;
    for (int i = c0; i < bh; ++i) v_min = std::min(v_min, st.phases[i].v_end_mps);
    EXPECT_LT(v_min, 18.0 - 1.0);  // the coast enters the zone below the limit
    // Full power from the zone's end, then (at 1450 s) a coast above V, and the hold at V.
    EXPECT_EQ(st.phases[bh + 1].kind, PhaseKind::kPower);
    EXPECT_EQ(st.phases[bh + 1].x_start_m, 13000.0);
    int r = bh + 1;
    while (st.phases[r].kind == PhaseKind::kPower) ++r;
    if (T == 1450.0) {
      EXPECT_EQ(st.phases[r].kind, PhaseKind::kCoast);
      EXPECT_LT(st.phases[r].x_start_m, 14000.0);
      double v_top = 0.0;
      while (st.phases[r].kind == PhaseKind::kCoast) v_top = std::max(v_top, st.phases[r++].v_end_mps);
      EXPECT_GT(v_top, V);
    }
    EXPECT_EQ(st.phases[r].kind, PhaseKind::kHold);
    EXPECT_EQ(st.phases[r].v_start_mps, V);
    const double h = 0.1;
    expect_arrival_slope(solver, train, track, TimeWindows::unconstrained(3, 0.0, T), st, h);
    std::cout << "coast into a zone below V, T = " << T << " s: exact " << st.energy << ", V = " << V << ", coast from "
              << st.phases[c0].x_start_m << " m, dip to " << v_min << " m/s, braking hold from " << hb.x_start_m << " m\n";
#ifdef TTSEP_GRADED_WITH_REFERENCE
    expect_within_reference_mesh(train, track, T, st.energy);
#endif
  }
}

}  // namespace ttsep
