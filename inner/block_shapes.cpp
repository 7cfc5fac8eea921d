#include "inner/block_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ttsep::detail {

namespace {

using Wait = ShapeRow::Wait;

// --- trajectories ---------------------------------------------------------------------

void tangent(TrajectoryBuilder& tb) {
  auto& t = tb.t;
  t.lambda = tb.phi_slope(tb.w);
  t.mu = tb.psi(tb.w);
  t.entry = direction(tb.u_in.value(), tb.w.value());
  tb.add_arc(t.entry, tb.u_in, tb.w, tb.in_gap, tb.w_gap);
  const Jet hold = tb.sigma * tb.spec.length_m;
  t.hold_length_m = hold.value();
  tb.add_hold(tb.w, hold, tb.w_gap);
  if (tb.spec.final) {
    t.exit = PhaseKind::kCoast;
    tb.add_coast_brake(tb.w);
  } else {
    tb.add_exit(direction(tb.w.value(), tb.u_out.value()), tb.w, tb.w_gap);
  }
}

// The cuts of phi at w: the line through (w, phi(w)) with slope phi'(w) (1 -+ sigma).
void cut(TrajectoryBuilder& tb, bool peak) {
  auto& t = tb.t;
  const Jet slope = tb.phi_slope(tb.w);
  const Jet kappa = -tb.sigma * slope;
  t.lambda = peak ? Jet(slope + kappa) : Jet(slope - kappa);
  t.mu = t.lambda * tb.w - tb.phi(tb.w);
  t.entry = peak ? PhaseKind::kPower : PhaseKind::kCoast;
  tb.add_arc(t.entry, tb.u_in, tb.w, tb.in_gap, tb.w_gap);
  if (tb.spec.final) {
    t.exit = PhaseKind::kCoast;
    tb.add_coast_brake(tb.w);
  } else {
    tb.add_exit(peak ? PhaseKind::kCoast : PhaseKind::kPower, tb.w, tb.w_gap);
  }
}
void peak(TrajectoryBuilder& tb) { cut(tb, true); }
void valley(TrajectoryBuilder& tb) { cut(tb, false); }

// The peak's arcs, the line through (w, phi(w)) and (u_out, L_out); the coast falls from w.
void peak_exit_line(TrajectoryBuilder& tb) {
  if (tb.spec.final) return tb.fail();
  auto& t = tb.t;
  const Jet drop = tb.w - tb.u_out;
  if (!(drop.value() > 0.0)) return tb.fail();
  const Jet phi_w = tb.phi(tb.w);
  const Jet line_out = tb.sigma * tb.scale.mu_ref;
  t.lambda = (phi_w - line_out) / drop;
  t.mu = t.lambda * tb.w - phi_w;
  t.entry = PhaseKind::kPower;
  tb.add_arc(t.entry, tb.u_in, tb.w, tb.in_gap, tb.w_gap);
  tb.add_exit(PhaseKind::kCoast, tb.w, tb.w_gap);
}

void pure(TrajectoryBuilder& tb) {
  auto& t = tb.t;
  t.lambda = tb.w * tb.scale.lambda_ref;
  t.mu = tb.sigma * tb.scale.mu_ref;
  if (tb.spec.final) {
    t.entry = t.exit = PhaseKind::kCoast;
    tb.add_coast_brake(tb.u_in);
  } else {
    t.entry = direction(tb.u_in.value(), tb.u_out.value());
    tb.add_exit(t.entry, tb.u_in, tb.in_gap);
  }
}

// A zero-price block inside a tail: kIdle brakes to z_w u_in and coasts into the end signal
// (of the runs without traction that take the block's time, the one leaving the most speed
// for the pins after it); kIdleLate coasts to z_w u_in and brakes into it (the one arriving
// slowest). sigma is unused (see BlockModel::continuity_row).
void zero_price_inside(TrajectoryBuilder& tb, bool brake_first) {
  auto& t = tb.t;
  const Jet v1 = tb.w * tb.u_in;
  if (tb.spec.first || !(v1.value() > 0.0) || v1.value() >= tb.v_top) return tb.fail();
  t.entry = brake_first ? PhaseKind::kBrake : PhaseKind::kCoast;
  t.exit = brake_first ? PhaseKind::kCoast : PhaseKind::kBrake;
  if (brake_first) {
    tb.add_brake(tb.u_in, v1);
    tb.add_coast(v1, tb.u_out);
  } else {
    tb.add_coast(tb.u_in, v1);
    tb.add_brake(v1, tb.u_out);
  }
}

void idle(TrajectoryBuilder& tb) {
  if (!tb.spec.final) return zero_price_inside(tb, true);
  auto& t = tb.t;
  const Jet v1 = tb.w * tb.u_in;
  const Jet u_brake = tb.sigma * v1;
  if (!(v1.value() > 0.0) || !(u_brake.value() > 0.0) || v1.value() >= tb.v_top) return tb.fail();
  t.entry = t.exit = PhaseKind::kBrake;
  t.brake_speed_mps = u_brake.value();
  tb.add_brake(tb.u_in, v1);
  tb.add_coast(v1, u_brake);
  tb.add_brake(u_brake, constant(0.0));
}

void idle_late(TrajectoryBuilder& tb) {
  if (tb.spec.final) return tb.fail();
  zero_price_inside(tb, false);
}

void wait_end_late(TrajectoryBuilder& tb) {
  auto& t = tb.t;
  const Jet u_b = tb.w * tb.u_in;
  if (tb.spec.first || !tb.spec.final || !(u_b.value() > 0.0) || !(u_b.value() <= tb.u_in.value()))
    return tb.fail();
  t.entry = PhaseKind::kCoast;
  t.exit = PhaseKind::kBrake;
  t.brake_speed_mps = u_b.value();
  tb.add_coast(tb.u_in, u_b);
  tb.add_brake(u_b, constant(0.0));
  tb.add_wait(tb.sigma * tb.spec.time_s);
}

void wait_start(TrajectoryBuilder& tb) {
  auto& t = tb.t;
  if (!tb.spec.first || tb.spec.final) return tb.fail();
  t.lambda = tb.w * tb.scale.lambda_ref;
  t.entry = t.exit = PhaseKind::kPower;
  tb.add_wait(tb.sigma * tb.spec.time_s);
  tb.add_power(constant(0.0), tb.u_out, kUnknownGap, tb.out_gap);
}

void wait_end(TrajectoryBuilder& tb) {
  auto& t = tb.t;
  const double a = tb.z_w;
  if (tb.spec.first || !tb.spec.final || !std::isfinite(a)) return tb.fail();
  const double r0 = tb.train.r0_mps2;
  t.entry = t.exit = PhaseKind::kCoast;
  const Jet wait = tb.sigma * tb.spec.time_s;
  if (a <= 0.0) {
    // Even braking all the way only just stops at x_n: the line is below zero, a r0 v.
    t.lambda = tb.w * r0;
    t.entry = t.exit = PhaseKind::kBrake;
    tb.add_brake(tb.u_in, constant(0.0));
    tb.add_wait(wait);
    return;
  }
  Jet v1 = tb.u_in;
  if (a <= 1.0) {
    t.entry = PhaseKind::kBrake;
    v1 = tb.w * tb.u_in;
    tb.add_brake(tb.u_in, v1);
  } else {
    t.lambda = (tb.w - 1.0) * r0;
  }
  tb.add_coast(v1, constant(0.0));
  tb.add_wait(wait);
}

// Full power from rest into the end signal; the wait before it takes up the rounding by
// which the pinned time exceeds the fastest run's (ChainContext::check bounds it by the
// window tolerance).
void fastest(TrajectoryBuilder& tb) {
  auto& t = tb.t;
  if (!tb.spec.first || tb.spec.final) return tb.fail();
  t.lambda = constant(0.0);
  t.mu = constant(std::numeric_limits<double>::infinity());
  t.entry = t.exit = PhaseKind::kPower;
  tb.add_wait(tb.sigma * tb.spec.time_s);
  tb.add_power(constant(0.0), tb.u_out, kUnknownGap, tb.out_gap);
}

// The fastest run's final brake from the entry speed to rest at x_n, then the wait that takes
// up the rounding of the earliest time before it (bounded by ChainContext::check).
void fastest_tail(TrajectoryBuilder& tb) {
  auto& t = tb.t;
  if (tb.spec.first || !tb.spec.final) return tb.fail();
  t.lambda = constant(0.0);
  t.mu = constant(std::numeric_limits<double>::infinity());
  t.entry = t.exit = PhaseKind::kBrake;
  t.brake_speed_mps = tb.u_in.value();
  tb.add_brake(tb.u_in, constant(0.0));
  tb.add_wait(tb.sigma * tb.spec.time_s);
}

// --- guesses --------------------------------------------------------------------------

constexpr double kNaNGuess = std::numeric_limits<double>::quiet_NaN();

double xi(const GuessInput& in, double v) { return coord_of(v, in.v_top_mps); }

Guess pure_line(const GuessInput& in) {
  return {in.traj.lambda.value() / in.scale.lambda_ref, in.traj.mu.value() / in.scale.mu_ref};
}

// The same block with its hold or wait time moved to a terminal wait: the crawl of a
// tangent block at a hold speed near 0 becomes the wait continuously.
double held_fraction(const GuessInput& in) {
  double held_s = 0.0;
  for (int p = 0; p < in.traj.n_pieces; ++p) {
    const PhaseKind k = in.traj.pieces[p].kind;
    if (k == PhaseKind::kHold || k == PhaseKind::kWait) held_s += in.traj.pieces[p].integrals.time_s;
  }
  return held_s / in.block_time_s;
}
Guess wait_start_guess(const GuessInput& in) {
  const double lambda = std::min(in.traj.lambda.value(), in.train.r0_mps2);
  return {lambda / in.scale.lambda_ref, held_fraction(in)};
}
Guess wait_end_guess(const GuessInput& in) {
  if (in.from == BlockShape::kIdle) return {in.z_w, in.tol.wait_time_rel};
  const double r0 = in.train.r0_mps2;
  const double lambda = std::min(in.traj.lambda.value(), r0);
  return {r0 > 0.0 ? 1.0 + std::max(0.0, lambda) / r0 : 1.0, held_fraction(in)};
}
Guess wait_end_late_guess(const GuessInput& in) {
  // Brake where the block braked (or half-way down), wait what it held.
  const double u_b = in.traj.brake_speed_mps > 0.0 ? in.traj.brake_speed_mps : 0.5 * in.u_in_mps;
  return {in.u_in_mps > 0.0 ? std::min(1.0, u_b / in.u_in_mps) : 0.5,
          std::max(0.0, held_fraction(in))};
}

// Restart after a broken condition: tangent-family shapes keep the speed (from a pure
// block, its line's tangent point), a cut starts a little off the tangent.
Guess restart_running(const GuessInput& in, double sigma) {
  return {in.from == BlockShape::kPure ? xi(in, in.w_mps) : in.z_w, sigma};
}
Guess restart_tangent(const GuessInput& in) { return restart_running(in, 0.0); }
Guess restart_cut(const GuessInput& in) { return restart_running(in, -in.tol.secant_start_sigma); }
Guess restart_idle(const GuessInput&) { return {0.8, 0.6}; }
Guess restart_idle_late(const GuessInput&) { return {0.9, 1.0}; }

// Continuous switches, where a continuation stalls.
Guess switch_tangent(const GuessInput& in) { return {xi(in, in.w_mps), 0.0}; }
Guess switch_cut(const GuessInput& in, bool peak) {
  // From one arc to two: the new arc appears at one end of the block, so the cut starts at
  // that end's speed, on the slope of the pure line.
  if (in.from == BlockShape::kPure && in.traj.n_pieces > 0) {
    const bool coasting = in.traj.entry == PhaseKind::kCoast;
    const double a = peak == coasting ? in.u_in_mps : in.u_out_mps;
    if (a > 0.0 && a < in.v_top_mps) {
      return {xi(in, a), -std::max(in.tol.secant_switch_sigma,
                                   std::abs(in.traj.lambda.value() / in.train.phi_slope(a) - 1.0))};
    }
  }
  return {xi(in, in.w_mps), -in.tol.secant_switch_sigma};
}
Guess switch_peak(const GuessInput& in) { return switch_cut(in, true); }
Guess switch_valley(const GuessInput& in) { return switch_cut(in, false); }
Guess switch_idle(const GuessInput& in) {
  return {1.0 - in.tol.zero_price_entry_offset, std::min(1.0, in.traj.brake_speed_mps / in.u_in_mps)};
}
Guess switch_idle_late(const GuessInput& in) { return {1.0 - in.tol.zero_price_entry_offset, 1.0}; }
Guess fastest_guess(const GuessInput&) { return {0.0, 0.0}; }
// From a peak, the same line: its value at the exit speed (NaN from any other shape, which
// fails at once).
Guess peak_exit_line_guess(const GuessInput& in) {
  if (in.from != BlockShape::kPeak || in.final) return {kNaNGuess, kNaNGuess};
  return {in.z_w, (in.traj.lambda.value() * in.u_out_mps - in.traj.mu.value()) / in.scale.mu_ref};
}

constexpr Placement kAnywhere{true, true, true, true, false};
constexpr Placement kTailOrLast{false, true, true, false, true};
constexpr Placement kTailInside{false, true, false, false, true};
constexpr Placement kFirstOfSeveral{true, false, false, false, false};
constexpr Placement kLastOfSeveral{false, false, true, false, false};
constexpr Placement kNotFinal{true, true, false, false, false};

// clang-format off
constexpr ShapeRow kRows[kShapeCount] = {
  // shape                  name               placement        speed  zero   after0 evolves hold   mu=inf switch wait
  {BlockShape::kTangent,    "tangent",         kAnywhere,       true,  false, false, true,   true, false,  false, Wait::kNone,
   tangent,       restart_tangent,     switch_tangent},
  {BlockShape::kPure,       "pure",            kAnywhere,       false, false, false, false,  false, false, false, Wait::kNone,
   pure,          pure_line,           pure_line},
  {BlockShape::kPeak,       "peak",            kAnywhere,       true,  false, false, true,   false, false, false, Wait::kNone,
   peak,          restart_cut,         switch_peak},
  {BlockShape::kValley,     "valley",          kAnywhere,       true,  false, false, true,   false, false, false, Wait::kNone,
   valley,        restart_cut,         switch_valley},
  {BlockShape::kIdle,       "zero_price",      kTailOrLast,     false, true,  true,  false,  false, false, false, Wait::kNone,
   idle,          restart_idle,        switch_idle},
  {BlockShape::kWaitStart,  "wait_start",      kFirstOfSeveral, false, false, false, false,  false, false, false, Wait::kFirstPiece,
   wait_start,    wait_start_guess,    wait_start_guess},
  {BlockShape::kWaitEnd,    "wait_end",        kLastOfSeveral,  false, false, true,  false,  false, false, false, Wait::kLastPiece,
   wait_end,      wait_end_guess,      wait_end_guess},
  {BlockShape::kIdleLate,   "zero_price_late", kTailInside,     false, true,  true,  false,  false, false, false, Wait::kNone,
   idle_late,     restart_idle_late,   switch_idle_late},
  {BlockShape::kWaitEndLate, "wait_end_late",  kLastOfSeveral,  false, false, true,  false,  false, false, false, Wait::kLastPiece,
   wait_end_late, wait_end_late_guess, wait_end_late_guess},
  {BlockShape::kFastest,    "fastest",         kFirstOfSeveral, false, false, false, false,  false, true, false, Wait::kNone,
   fastest,       fastest_guess,       fastest_guess},
  {BlockShape::kFastestTail, "fastest_tail",   kLastOfSeveral,  false, false, false, false,  false, true, false, Wait::kNone,
   fastest_tail,  fastest_guess,       fastest_guess},
  {BlockShape::kPeakExitLine, "peak_exit_line", kNotFinal,    true,  false, false, false,  false, false, true, Wait::kNone,
   peak_exit_line, peak_exit_line_guess, peak_exit_line_guess},
};
// clang-format on

constexpr bool rows_in_order() {
  for (int i = 0; i < kShapeCount; ++i) {
    if (static_cast<int>(kRows[i].shape) != i) return false;
  }
  return true;
}
static_assert(rows_in_order(), "the rows follow the order of BlockShape");

}  // namespace

const ShapeRow& shape_row(BlockShape shape) {
  static_assert(sizeof(kRows) / sizeof(kRows[0]) == kShapeCount, "one row per shape");
  return kRows[static_cast<int>(shape)];
}
const ShapeRow* shape_rows_begin() { return kRows; }
const ShapeRow* shape_rows_end() { return kRows + kShapeCount; }

const char* to_string(BlockShape shape) {
  const int i = static_cast<int>(shape);
  return i >= 0 && i < kShapeCount ? kRows[i].name : "?";
}

bool shape_fits(BlockShape shape, int k, int n, BlockShape next) {
  const Placement& p = shape_row(shape).placement;
  const bool first = k == 0, final = k + 1 == n;
  if (first && final) return p.alone;
  if (first) return p.first && (!p.zero_line_after || shape_row(next).may_follow_zero_price);
  if (final) return p.final;
  return p.middle && (!p.zero_line_after || shape_row(next).may_follow_zero_price);
}

}  // namespace ttsep::detail
