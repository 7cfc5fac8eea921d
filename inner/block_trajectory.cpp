#include "inner/block_trajectory.hpp"

#include <algorithm>

namespace ttsep::detail {

namespace {

// The Jet of an integral from v_lo to v_hi (signed) whose integrand is rate_lo at v_lo and
// rate_hi at v_hi.
Jet integral(double value, double rate_lo, const Jet& v_lo, double rate_hi, const Jet& v_hi) {
  return Jet(value, rate_hi * v_hi.derivatives() - rate_lo * v_lo.derivatives());
}

}  // namespace

Jet TrajectoryBuilder::phi(const Jet& v) const {
  return Jet(train.phi(v.value()), train.phi_slope(v.value()) * v.derivatives());
}

Jet TrajectoryBuilder::phi_slope(const Jet& v) const {
  // phi'' = 2 r1 + 6 r2 v
  const double curvature = 2.0 * train.r1_per_s + 6.0 * train.r2_per_m * v.value();
  return Jet(train.phi_slope(v.value()), curvature * v.derivatives());
}

Jet TrajectoryBuilder::psi(const Jet& v) const {
  // psi' = v phi''
  const double slope = v.value() * (2.0 * train.r1_per_s + 6.0 * train.r2_per_m * v.value());
  return Jet(train.psi(v.value()), slope * v.derivatives());
}

void TrajectoryBuilder::add(PhaseKind kind, double v0, double v1, const ArcIntegrals& a,
                            const Jet& distance, const Jet& time) {
  t.pieces[t.n_pieces++] = Piece{kind, v0, v1, a};
  t.distance_m += distance;
  t.time_s += time;
  t.energy += a.energy;
}

void TrajectoryBuilder::add_power(const Jet& v0, const Jet& v1, double gap0, double gap1) {
  const ArcIntegrals a = integrals.power_log_gap(v0.value(), v1.value(), gap0, gap1);
  const ArcRates r0 = integrals.power_rates(v0.value(), gap0);
  const ArcRates r1 = integrals.power_rates(v1.value(), gap1);
  add(PhaseKind::kPower, v0.value(), v1.value(), a,
      integral(a.distance_m, r0.distance_s, v0, r1.distance_s, v1),
      integral(a.time_s, r0.time_s2_per_m, v0, r1.time_s2_per_m, v1));
  t.pieces[t.n_pieces - 1].log_gap0 = gap0;
  t.pieces[t.n_pieces - 1].log_gap1 = gap1;
}

void TrajectoryBuilder::add_coast(const Jet& v0, const Jet& v1) {
  // Speed falls from v0 to v1: the integrals run from v1 up to v0.
  const ArcIntegrals a = integrals.coast(v0.value(), v1.value());
  const ArcRates r0 = integrals.coast_rates(v0.value()), r1 = integrals.coast_rates(v1.value());
  add(PhaseKind::kCoast, v0.value(), v1.value(), a,
      integral(a.distance_m, r1.distance_s, v1, r0.distance_s, v0),
      integral(a.time_s, r1.time_s2_per_m, v1, r0.time_s2_per_m, v0));
}

void TrajectoryBuilder::add_brake(const Jet& v0, const Jet& v1) {
  const ArcIntegrals a = integrals.brake(v0.value(), v1.value());
  const ArcRates r0 = integrals.brake_rates(v0.value()), r1 = integrals.brake_rates(v1.value());
  add(PhaseKind::kBrake, v0.value(), v1.value(), a,
      integral(a.distance_m, r1.distance_s, v1, r0.distance_s, v0),
      integral(a.time_s, r1.time_s2_per_m, v1, r0.time_s2_per_m, v0));
}

void TrajectoryBuilder::add_arc(PhaseKind kind, const Jet& v0, const Jet& v1, double gap0,
                                double gap1) {
  if (kind == PhaseKind::kPower) {
    add_power(v0, v1, gap0, gap1);
  } else {
    add_coast(v0, v1);
  }
}

void TrajectoryBuilder::add_hold(const Jet& v, const Jet& length_m, double gap) {
  const ArcIntegrals a = integrals.hold(v.value(), length_m.value());
  add(PhaseKind::kHold, v.value(), v.value(), a, length_m, Jet(length_m / v));
  t.pieces[t.n_pieces - 1].log_gap0 = t.pieces[t.n_pieces - 1].log_gap1 = gap;
}

void TrajectoryBuilder::add_wait(const Jet& time_s) {
  add(PhaseKind::kWait, 0.0, 0.0, ArcIntegrals{0.0, time_s.value(), 0.0}, constant(0.0), time_s);
}

void TrajectoryBuilder::add_coast_brake(const Jet& from) {
  if (!(t.lambda.value() > 0.0)) {
    fail();
    return;
  }
  const Jet u_brake = t.mu / t.lambda;
  if (!(u_brake.value() > 0.0) || !std::isfinite(u_brake.value()) || u_brake.value() >= v_top) {
    fail();
    return;
  }
  t.brake_speed_mps = u_brake.value();
  add_coast(from, u_brake);
  add_brake(u_brake, constant(0.0));
}

void TrajectoryBuilder::add_exit(PhaseKind kind, const Jet& from, double gap_from) {
  t.exit = kind;
  // (Within the tolerance of the Pontryagin check a coast may end a hair below the zero:
  // a zero-price block after it needs the line to cross zero right at u_out.)
  const double lambda = t.lambda.value(), mu = t.mu.value();
  const double u_zero = lambda > 0.0 ? mu / lambda : -1.0;
  const bool below =
      lambda * u_out.value() - mu < -tol.line_below_zero_rel * std::max(1.0, mu);
  if (brake_exits && kind == PhaseKind::kCoast && below && u_zero > u_out.value() &&
      u_zero < from.value()) {
    const Jet zero = t.mu / t.lambda;
    add_coast(from, zero);
    add_brake(zero, u_out);
    t.exit = PhaseKind::kBrake;
    return;
  }
  add_arc(kind, from, u_out, gap_from, out_gap);
}

}  // namespace ttsep::detail
