#include "inner/single_journey.hpp"

#include <cmath>

namespace ttsep::detail {

bool solve_single_journey(ChainContext& ctx, PinnedChain& st) {
  st.pins.clear();
  const double d = ctx.track.length_m();
  const double tau = ctx.windows.arrive_s - ctx.windows.depart_s;
  const Train& tr = ctx.train;
  const double v_top = ctx.integrals.top_speed_mps();
  // The searches run in xi (v = v_top (1 - e^-xi)) with the gap to the top speed passed on
  // exactly, as the block model does: on a long line the tight runs power to within 1e-10
  // of the top speed, where a speed rounded to a double has lost the gap and with it the
  // power arc's length.
  auto power_to = [&](double xi) {
    const double v = ctx.speed(xi), log_gap = BlockModel::log_gap_of(ctx.integrals, ctx.tol, xi, v);
    return std::isfinite(log_gap)
               ? ctx.integrals.power_log_gap(0.0, v, kUnknownGap, log_gap)
               : ctx.integrals.power(0.0, v, -1.0, v_top * std::exp(-xi));
  };
  auto hold_of = [&](double xi) {
    const double w = ctx.speed(xi);
    const double u = tr.psi(w) / tr.phi_slope(w);
    return d - power_to(xi).distance_m - ctx.integrals.coast(w, u).distance_m -
           ctx.integrals.brake(u, 0.0).distance_m;
  };
  auto time_of = [&](double xi) {
    const double w = ctx.speed(xi);
    const double u = tr.psi(w) / tr.phi_slope(w);
    return power_to(xi).time_s + ctx.integrals.coast(w, u).time_s +
           ctx.integrals.brake(u, 0.0).time_s + hold_of(xi) / w;
  };
  const double xi_hi = ctx.tol.xi_max;
  double xi_lo = ctx.coord(std::min(ctx.tol.crawl_speed_mps, ctx.tol.crawl_speed_top_fraction * v_top));
  if (hold_of(xi_lo) <= 0.0) return false;
  const double xi_crit = hold_of(xi_hi) >= 0.0 ? xi_hi : toms748(hold_of, xi_lo, xi_hi);
  if (time_of(xi_crit) <= tau) {
    while (time_of(xi_lo) < tau) xi_lo *= 0.5;
    const double xi = toms748([&](double x) { return time_of(x) - tau; }, xi_lo, xi_crit);
    st.z = Unknowns(xi, std::max(0.0, hold_of(xi) / d));
    st.shapes = {BlockShape::kTangent};
    return true;
  }
  // Power-coast-brake: for a peak speed a the coast ends where the distance is used up,
  // and the time falls monotonically from the tangent's at xi_crit to the fastest run's.
  auto brake_start = [&](double xi_a) {
    const double a = ctx.speed(xi_a);
    const double x_power = power_to(xi_a).distance_m;
    auto rest = [&](double u) {
      return x_power + ctx.integrals.coast(a, u).distance_m + ctx.integrals.brake(u, 0.0).distance_m - d;
    };
    if (rest(a) >= 0.0) return a;
    double u_lo = 1e-6 * a;
    while (rest(u_lo) < 0.0 && u_lo > 1e-300) u_lo *= 1e-3;
    return toms748(rest, u_lo, a);
  };
  auto pcb_time = [&](double xi_a) {
    const double a = ctx.speed(xi_a);
    const double u = brake_start(xi_a);
    return power_to(xi_a).time_s + ctx.integrals.coast(a, u).time_s + ctx.integrals.brake(u, 0.0).time_s;
  };
  auto power_brake = [&](double xi_a) {
    return power_to(xi_a).distance_m + ctx.integrals.brake(ctx.speed(xi_a), 0.0).distance_m - d;
  };
  // On a line too long for the peak to fall short of 15 ulps below the top speed the
  // tightest run this family can give is the one at xi_hi.
  const double xi_max = power_brake(xi_hi) >= 0.0 ? toms748(power_brake, xi_crit, xi_hi) : xi_hi;
  if (!(pcb_time(xi_max) < tau)) return false;
  const double xi_a = toms748([&](double x) { return pcb_time(x) - tau; }, xi_crit, xi_max);
  const double a = ctx.speed(xi_a);
  const double u = brake_start(xi_a);
  if (!(u < a)) return false;
  // Line through (a, phi(a)) crossing zero at u: lambda (a - u) = phi(a).
  const double lambda = tr.phi(a) / (a - u);
  st.z = Unknowns(xi_a, -(lambda - tr.phi_slope(a)) / tr.phi_slope(a));
  st.shapes = {BlockShape::kPeak};
  return ctx.newton(st);
}

}  // namespace ttsep::detail
