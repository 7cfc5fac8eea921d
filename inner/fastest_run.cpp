#include "inner/fastest_run.hpp"

// Full power from rest, full brake to rest at x_n, switching where the two curves meet.
//
// Times on the power arc are not taken as power(0, v).time: near the top speed the speed at a
// given distance is only known to an ulp, and x(v) is so steep there (dx/dv ~ 1/(v_top - v))
// that an ulp in v is metres in x.  Instead, with dt - dx/v_top = v dv/(v_top q(v)) on a power
// arc (P - phi = (v_top - v) q),
//     t(x) = x / v_top + (1/v_top) int_0^{v(x)} u/q(u) du,
// whose second term is insensitive to v.  Likewise the switch position is taken from the brake
// side, X - brake(u, 0).distance, which is well conditioned in u.

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

#include "inner/rational_integrals.hpp"

namespace ttsep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Root of an increasing f on [a, b] with f(a) < 0 < f(b), to adjacent doubles.
template <class F>
double increasing_root(const F& f, double a, double b, double fa, double fb) {
  std::uintmax_t max_iter = 200;
  const auto bracket = boost::math::tools::toms748_solve(
      f, a, b, fa, fb,
      boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits), max_iter);
  a = bracket.first;
  b = bracket.second;
  fa = f(a);
  fb = f(b);
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  for (int i = 0; i < 64 && fa < 0.0 && fb > 0.0; ++i) {
    const double mid = 0.5 * (a + b);
    if (mid <= a || mid >= b) break;
    const double fm = f(mid);
    if (fm == 0.0) return mid;
    if (fm < 0.0) {
      a = mid;
      fa = fm;
    } else {
      b = mid;
      fb = fm;
    }
  }
  return std::abs(fa) <= std::abs(fb) ? a : b;
}

}  // namespace

FastestRun fastest_run(const PhaseIntegrals& integrals, const Track& track) {
  FastestRun run;
  const auto& xs = track.signals_m;
  const std::size_t count = xs.size();
  const double vt = integrals.top_speed_mps();
  if (!track.validate().empty() || !(std::isfinite(vt) && vt > 0.0)) {
    run.switch_position_m = run.switch_speed_mps = kNaN;
    run.signal_times_s.assign(count, kNaN);
    run.signal_speeds_mps.assign(count, kNaN);
    return run;
  }
  const double x0 = xs.front();
  const double length = xs.back() - x0;

  // Switch speed u: power(0,u).distance + brake(u,0).distance = X.
  auto excess = [&](double u) {
    return integrals.power(0.0, u).distance_m + integrals.brake(u, 0.0).distance_m - length;
  };
  double gap = vt / 1024.0;
  double hi = vt - gap;
  double f_hi = excess(hi);
  while (!(f_hi > 0.0)) {  // a very long track: the switch speed is extremely close to v_top
    gap /= 1024.0;
    const double next = vt - gap;
    if (!(next > hi && next < vt)) break;  // stays below the top speed, where power() is finite
    hi = next;
    f_hi = excess(hi);
  }
  const double u = f_hi > 0.0 ? increasing_root(excess, 0.0, hi, -length, f_hi) : hi;
  const double brake_length = integrals.brake(u, 0.0).distance_m;
  const double x_switch = length - brake_length;  // relative to x0

  const Train& train = integrals.train();
  const auto factor =
      detail::PowerFactor::make(train.r0_mps2, train.r1_per_s, train.r2_per_m, vt);
  const auto excess_time = detail::RationalIntegral::make(
      detail::Quadratic::make(factor.c2, factor.c1, factor.c0), 1.0, 0.0);
  // Time after departure at distance x (relative) on the power arc, speed v there.
  auto power_time = [&](double x, double v) { return (x + excess_time(0.0, v)) / vt; };
  const double t_switch = power_time(x_switch, u);

  run.switch_position_m = x0 + x_switch;
  run.switch_speed_mps = u;
  run.signal_times_s.resize(count);
  run.signal_speeds_mps.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    const double x = xs[j] - x0;
    double v, t;
    if (j == 0) {
      v = 0.0;
      t = 0.0;
    } else if (j + 1 == count) {
      v = 0.0;
      t = t_switch + integrals.brake(u, 0.0).time_s;
    } else if (x <= x_switch) {
      auto f = [&](double w) { return integrals.power(0.0, w).distance_m - x; };
      const double fu = f(u);
      v = fu > 0.0 ? increasing_root(f, 0.0, u, -x, fu) : u;
      t = power_time(x, v);
    } else {
      const double to_go = length - x;
      auto f = [&](double w) { return integrals.brake(w, 0.0).distance_m - to_go; };
      const double fu = f(u);
      v = fu > 0.0 ? increasing_root(f, 0.0, u, -to_go, fu) : u;
      t = t_switch + integrals.brake(u, v).time_s;
    }
    run.signal_speeds_mps[j] = v;
    run.signal_times_s[j] = t;
  }
  return run;
}

}  // namespace ttsep
