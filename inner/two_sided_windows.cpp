#include "inner/two_sided_windows.hpp"

#include <cmath>
#include <limits>

#include "inner/pinned_chain.hpp"

namespace ttsep {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Just below the speed from which a full brake stops exactly over rest_m (where rounding could
// not stop); NaN where none.
double highest_stopping_speed_mps(const PhaseIntegrals& pi, double rest_m) {
  auto stop_short = [&](double v) { return pi.brake(v, 0.0).distance_m - rest_m; };
  const double v_top = pi.top_speed_mps();
  const double v_stop = stop_short(v_top * (1.0 - 1e-12)) > 0.0
                            ? detail::toms748(stop_short, 0.0, v_top * (1.0 - 1e-12))
                            : v_top * (1.0 - 1e-12);
  return v_stop * (1.0 - 1e-9);
}
}  // namespace

double quickest_to_rest_s(const PhaseIntegrals& pi, double v_mps, double length_m) {
  const ArcIntegrals stop = pi.brake(v_mps, 0.0);
  if (stop.distance_m > length_m) return kInf;
  auto short_of = [&](double u) {
    return pi.power(v_mps, u).distance_m + pi.brake(u, 0.0).distance_m - length_m;
  };
  // The power arc's distance grows without bound towards the top speed: a root exists.
  const double v_top = pi.top_speed_mps();
  double hi = v_mps + 0.5 * (v_top - v_mps);
  while (!(short_of(hi) > 0.0) && v_top - hi > 1e-12 * v_top) hi = v_top - 0.25 * (v_top - hi);
  if (!(short_of(hi) > 0.0)) return kInf;
  const double u = short_of(v_mps) >= 0.0 ? v_mps : detail::toms748(short_of, v_mps, hi);
  return pi.power(v_mps, u).time_s + pi.brake(u, 0.0).time_s;
}

double least_speed_to_rest_mps(const PhaseIntegrals& pi, double rest_m, double left_s) {
  if (!(quickest_to_rest_s(pi, 0.0, rest_m) > left_s)) return 0.0;  // from rest in time
  // The quickest time falls as the speed rises, up to the speed from which a full brake
  // stops exactly at the end.
  const double v_hi = highest_stopping_speed_mps(pi, rest_m);
  if (!std::isfinite(v_hi) || !(quickest_to_rest_s(pi, v_hi, rest_m) <= left_s)) return 0.0;
  const double v_j = detail::toms748(
      [&](double v) { return quickest_to_rest_s(pi, v, rest_m) - left_s; }, 0.0, v_hi);
  return v_j > 0.0 ? v_j : 0.0;
}

double longest_run_into_speed_s(const PhaseIntegrals& pi, double stretch_m, double v_mps) {
  if (!(pi.power(0.0, v_mps).distance_m > stretch_m)) return kInf;  // may stop and wait inside
  const double v_i = detail::toms748(
      [&](double v) { return pi.power(v, v_mps).distance_m - stretch_m; }, 0.0, v_mps);
  if (!std::isfinite(v_i)) return kInf;
  return pi.power(v_i, v_mps).time_s;
}

double least_latest_after_earliest_s(const PhaseIntegrals& pi, const Track& track, double arrive_s,
                                     int i, int j, double earliest_s) {
  const int n = track.n_sections();
  const double v_j = least_speed_to_rest_mps(pi, track.signals_m[n] - track.signals_m[j], arrive_s - earliest_s);
  if (!(v_j > 0.0)) return -kInf;
  return earliest_s - longest_run_into_speed_s(pi, track.signals_m[j] - track.signals_m[i], v_j);
}

double greatest_earliest_before_latest_s(const PhaseIntegrals& pi, const Track& track,
                                         double arrive_s, int i, int j, double latest_s) {
  const int n = track.n_sections();
  const double rest_m = track.signals_m[n] - track.signals_m[j];
  const double stretch_m = track.signals_m[j] - track.signals_m[i];
  // In the forced speed v at x_j: the earliest time that forces it, E(v) = arrive - quickest
  // to rest, and the bound it gives x_i, G(v) = E(v) - longest run into v; both increase with v.
  const double v_hi = highest_stopping_speed_mps(pi, rest_m);
  if (!std::isfinite(v_hi) || !(pi.power(0.0, v_hi).distance_m > stretch_m)) return kInf;
  // Up to the speed whose full-power curve starts from rest at x_i there is no bound.
  const double v_lo = detail::toms748(
      [&](double v) { return pi.power(0.0, v).distance_m - stretch_m; }, 0.0, v_hi);
  if (!std::isfinite(v_lo)) return kInf;
  auto earliest = [&](double v) { return arrive_s - quickest_to_rest_s(pi, v, rest_m); };
  const double g_lo = earliest(v_lo) - pi.power(0.0, v_lo).time_s;
  auto excess = [&](double v) {
    return (v <= v_lo ? g_lo : earliest(v) - longest_run_into_speed_s(pi, stretch_m, v)) - latest_s;
  };
  if (excess(v_lo) > 0.0) return earliest(v_lo);
  if (!(excess(v_hi) > 0.0)) return kInf;
  const double v = detail::toms748(excess, v_lo, v_hi);
  // (No root found: the threshold, which is on the safe side.)
  return std::isfinite(v) ? earliest(v) : earliest(v_lo);
}

}  // namespace ttsep
