#include "inner/phase_integrals.hpp"

// Closed forms of the phase integrals for Davis resistance (no quadrature).
//
// Power.  P - phi(v) = (v_top - v) q(v),  q(v) = c2 v^2 + c1 v + c0  (c2 = r2, c1 = r1 + r2 v_top,
// c0 = r(v_top) = P/v_top), and q(v_top) = phi'(v_top).  Partial fractions, k = 1 (time) and
// k = 2 (distance):
//     v^k / ((v_top - v) q(v)) = A_k/(v_top - v) + (B_k v + C_k)/q(v),
//     A_k = v_top^k / q(v_top),
//     B_1 = v_top c2 / q(v_top),        C_1 = -c0 / q(v_top),
//     B_2 = -(c1 v_top + c0) / q(v_top), C_2 = -v_top c0 / q(v_top)
// (each a ratio of sums of positive terms: no cancellation in the coefficients).  In the
// partial-fraction form of q the coefficients are taken as residues of the whole integrand,
// alpha_k = rho+^k / ((v_top - rho+) s) and beta_k (m-scaled residue at rho-), again without
// cancellation.  The roots of P - phi all have modulus >= v_top, so q's smallest root modulus
// R >= v_top.
//
// Where the integrand is small compared with its partial-fraction terms the terms cancel:
// A_k/(v_top - v) exceeds the integrand by (v_top/v)^k at most, so below v_top/8 the integrand
// v^k/(P - phi) is integrated by its Taylor series (radius v_top, 20 terms, all positive).
// Likewise g_k's closed form is used only above R/8 and its Taylor series below.
//
// Coast/brake.  Distance int v/(c + b v + a v^2), time int 1/(c + b v + a v^2) (c = r0 or
// Q + r0, b = r1, a = r2) via the shared helpers in rational_integrals.hpp; the time integral is
// a single term (atan or log1p form), the distance integral uses the Taylor series below R/8.

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

namespace ttsep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// phi(v) - P by compensated Horner (error-free products and sums): accurate to a few ulps of
// the result even when the result is tiny, as it is at the computed top speed.
double phi_minus_power(const Train& train, double v) {
  const double coeff[4] = {train.r2_per_m, train.r1_per_s, train.r0_mps2,
                           -train.power_w_per_kg};
  double p = coeff[0], err = 0.0;
  for (int i = 1; i < 4; ++i) {
    const double prod = p * v;
    const double prod_err = std::fma(p, v, -prod);
    const double sum = prod + coeff[i];
    const double bb = sum - prod;
    const double sum_err = (prod - (sum - bb)) + (coeff[i] - bb);
    err = err * v + (prod_err + sum_err);
    p = sum;
  }
  return p + err;
}

}  // namespace

PhaseIntegrals::PhaseIntegrals(const Train& train)
    : PhaseIntegrals(train, train.top_speed_mps(), false) {}

PhaseIntegrals PhaseIntegrals::on_gradient(const Train& train, double gradient_accel_mps2) {
  if (gradient_accel_mps2 == 0.0) return PhaseIntegrals(train);
  Train shifted = train;
  shifted.r0_mps2 = train.r0_mps2 - gradient_accel_mps2;
  // phi_a(v) = phi(v) - a v is convex with phi_a(0) = 0 < P: one positive root of phi_a = P.
  const double P = train.power_w_per_kg;
  auto f = [&](double v) { return shifted.phi(v) - P; };
  double hi = std::max(1.0, train.top_speed_mps());
  while (f(hi) <= 0.0) hi *= 2.0;
  std::uintmax_t max_iter = 200;
  const auto bracket = boost::math::tools::toms748_solve(
      f, 0.0, hi, -P, f(hi),
      boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits), max_iter);
  const double a = bracket.first, b = bracket.second;
  const double vt = std::abs(f(a)) <= std::abs(f(b)) ? a : b;
  return PhaseIntegrals(shifted, vt, true);
}

PhaseIntegrals::PhaseIntegrals(const Train& train, double top_speed_mps, bool shifted)
    : train_(train), v_top_(top_speed_mps) {
  const double r0 = train.r0_mps2, r1 = train.r1_per_s, r2 = train.r2_per_m;
  const double P = train.power_w_per_kg, Q = train.brake_mps2;
  const double vt = v_top_;
  // One Newton step on the residual of the rounded root gives the root's low part.
  if (std::isfinite(vt)) v_top_lo_ = -phi_minus_power(train, vt) / train.phi_slope(vt);

  const auto factor = detail::PowerFactor::make(r0, r1, r2, vt);
  c2_ = factor.c2;
  c1_ = factor.c1;
  c0_ = factor.c0;
  q_power_ = detail::Quadratic::make(c2_, c1_, c0_);
  const double qt = q_power_(vt);  // phi'(v_top)

  a_time_ = vt / qt;
  a_dist_ = vt * vt / qt;
  const double b1 = vt * c2_ / qt, c1n = -c0_ / qt;
  const double b2 = -(c1_ * vt + c0_) / qt, c2n = -vt * c0_ / qt;
  g_time_ = detail::LinearOverQuadratic::make(q_power_, b1, c1n);
  g_dist_ = detail::LinearOverQuadratic::make(q_power_, b2, c2n);
  if (q_power_.partial) {
    const double rp = q_power_.rho_plus, s = q_power_.s, m = q_power_.m;
    const double base = 1.0 / ((vt - rp) * s);
    g_time_.alpha = rp * base;
    g_dist_.alpha = rp * rp * base;
    const double bm = 1.0 / ((1.0 + m * vt) * s);
    g_time_.beta = m * bm;
    g_dist_.beta = -bm;
  }
  const double g_limit = q_power_.radius / 8.0;
  g_time_series_ = detail::PowerSeries::make(
      detail::linear_over_quadratic_taylor(q_power_, b1, c1n), 0, g_limit);
  g_dist_series_ = detail::PowerSeries::make(
      detail::linear_over_quadratic_taylor(q_power_, b2, c2n), 0, g_limit);

  // 1/(P - phi(v)) = sum_m t_m v^m:  P t_m = r0 t_{m-1} + r1 t_{m-2} + r2 t_{m-3}.
  std::array<double, detail::kSeriesTerms> t{};
  for (int m = 0; m < detail::kSeriesTerms; ++m) {
    double acc = m == 0 ? 1.0 : 0.0;
    if (m >= 1) acc += r0 * t[m - 1];
    if (m >= 2) acc += r1 * t[m - 2];
    if (m >= 3) acc += r2 * t[m - 3];
    t[m] = acc / P;
  }
  // Level track: the roots of P - phi have modulus >= v_top. With r0 - a < 0 the complex
  // roots of q can lie nearer 0 than v_top, and the series' radius is their modulus.
  const double f_limit = shifted ? std::min(vt, q_power_.radius) / 8.0 : vt / 8.0;
  f_time_series_ = detail::PowerSeries::make(t, 1, f_limit);
  f_dist_series_ = detail::PowerSeries::make(t, 2, f_limit);

  coast_dist_ = detail::RationalIntegral::make(detail::Quadratic::make(r2, r1, r0), 1.0, 0.0);
  brake_dist_ =
      detail::RationalIntegral::make(detail::Quadratic::make(r2, r1, r0 + Q), 1.0, 0.0);
}

ArcIntegrals PhaseIntegrals::power(double v0_mps, double v1_mps, double gap0_mps,
                                   double gap1_mps) const {
  return power_impl(v0_mps, v1_mps, gap0_mps, gap1_mps, kNaN, kNaN);
}

ArcIntegrals PhaseIntegrals::power_log_gap(double v0_mps, double v1_mps, double log_gap0,
                                           double log_gap1) const {
  return power_impl(v0_mps, v1_mps, -1.0, -1.0, log_gap0, log_gap1);
}

ArcIntegrals PhaseIntegrals::power_impl(double v0_mps, double v1_mps, double gap0_mps,
                                        double gap1_mps, double log_gap0,
                                        double log_gap1) const {
  if (std::isnan(v0_mps) || std::isnan(v1_mps)) return {kNaN, kNaN, kNaN};
  const bool swap = v1_mps < v0_mps;
  const double lo = swap ? v1_mps : v0_mps, hi = swap ? v0_mps : v1_mps;
  const double gap_hi = swap ? gap0_mps : gap1_mps;
  const double log_gap_lo = swap ? log_gap1 : log_gap0, log_gap_hi = swap ? log_gap0 : log_gap1;
  const double vt = v_top_;
  double x = 0.0, t = 0.0;

  auto whole_series = [&](double a, double b) {
    double st, sx;
    detail::integrate_pair(f_time_series_, f_dist_series_, a, b, st, sx);
    t += st;
    x += sx;
  };
  auto g_series = [&](double a, double b) {
    double st, sx;
    detail::integrate_pair(g_time_series_, g_dist_series_, a, b, st, sx);
    t += st;
    x += sx;
  };
  auto g_closed = [&](double a, double b) {
    const auto basis = q_power_.basis(a, b);
    t += g_time_.combine(q_power_, basis);
    x += g_dist_.combine(q_power_, basis);
  };
  auto closed = [&](double a, double b) {
    // int_a^b dv/(v_top - v) = ln((v_top - a)/(v_top - b)).
    double l;
    if (b == hi && std::isfinite(log_gap_hi)) {
      // From the true gaps' logarithms: exact however close b is to the top speed.
      const double log_gap_a = (a == lo && std::isfinite(log_gap_lo))
                                   ? log_gap_lo
                                   : std::log((vt - a) + v_top_lo_);
      l = log_gap_a - log_gap_hi;
    } else {
      const double gap_b = (b == hi && gap_hi >= 0.0) ? gap_hi : vt - b;
      l = std::log1p((b - a) / (gap_b + v_top_lo_));
    }
    t += a_time_ * l;
    x += a_dist_ * l;
    detail::for_segments(a, b, g_time_series_.limit, g_series, g_closed);
  };
  detail::for_segments(lo, hi, f_time_series_.limit, whole_series, closed);

  if (swap) {
    x = -x;
    t = -t;
  }
  return {x, t, train_.power_w_per_kg * t};
}

ArcIntegrals PhaseIntegrals::coast(double v0_mps, double v1_mps) const {
  // Speed falls from v0 to v1: the integrals run from v1 up to v0.
  ArcIntegrals a;
  coast_dist_.with_reciprocal(v1_mps, v0_mps, a.distance_m, a.time_s);
  return a;
}

ArcIntegrals PhaseIntegrals::brake(double v0_mps, double v1_mps) const {
  ArcIntegrals a;
  brake_dist_.with_reciprocal(v1_mps, v0_mps, a.distance_m, a.time_s);
  return a;
}

ArcIntegrals PhaseIntegrals::hold(double v_mps, double distance_m) const {
  return {distance_m, distance_m / v_mps, train_.resistance(v_mps) * distance_m};
}

}  // namespace ttsep
