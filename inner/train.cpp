#include "inner/train.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

namespace ttsep {

namespace {

// Shortest round-trip text of a double ("84000", "-1", "nan", "inf").
std::string format(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace

double Train::energy_kwh(double j_per_kg) const {
  if (!(mass_kg > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return j_per_kg * mass_kg * (1.0 + rotating_mass_factor) / 3.6e6;
}

double Train::top_speed_mps() const {
  const double P = power_w_per_kg, r0 = r0_mps2, r1 = r1_per_s, r2 = r2_per_m;
  if (!validate().empty()) return std::numeric_limits<double>::quiet_NaN();
  // Each term of phi alone reaching P bounds the root from above.
  double hi = std::numeric_limits<double>::infinity();
  if (r2 > 0.0) hi = std::min(hi, std::cbrt(P / r2));
  if (r1 > 0.0) hi = std::min(hi, std::sqrt(P / r1));
  if (r0 > 0.0) hi = std::min(hi, P / r0);
  auto f = [this, P](double v) { return phi(v) - P; };
  double f_hi = f(hi);
  while (f_hi < 0.0) {  // rounding in the bounds
    hi = std::nextafter(hi, std::numeric_limits<double>::infinity());
    f_hi = f(hi);
  }
  if (f_hi == 0.0) return hi;
  std::uintmax_t max_iter = 200;
  const auto bracket = boost::math::tools::toms748_solve(
      f, 0.0, hi, -P, f_hi,
      boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits), max_iter);
  // Finish by bisection down to adjacent doubles, then take the end with the smaller residual.
  double a = bracket.first, b = bracket.second;
  double fa = f(a), fb = f(b);
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  for (int i = 0; i < 64; ++i) {
    const double mid = 0.5 * (a + b);
    if (mid <= a || mid >= b) break;
    const double fm = f(mid);
    if (fm == 0.0) return mid;
    if ((fm < 0.0) == (fa < 0.0)) {
      a = mid;
      fa = fm;
    } else {
      b = mid;
      fb = fm;
    }
  }
  return std::abs(fa) <= std::abs(fb) ? a : b;
}

std::string Train::validate(const std::string& prefix) const {
  auto positive = [&](const char* field, double value) -> std::string {
    if (std::isfinite(value) && value > 0.0) return {};
    return prefix + "." + field + " = " + format(value) + ": must be finite and > 0";
  };
  auto nonnegative = [&](int index, double value) -> std::string {
    if (std::isfinite(value) && value >= 0.0) return {};
    return prefix + ".resistance[" + std::to_string(index) + "] = " + format(value) +
           ": must be finite and >= 0";
  };
  for (const std::string& message :
       {positive("power", power_w_per_kg), positive("brake", brake_mps2),
        nonnegative(0, r0_mps2), nonnegative(1, r1_per_s), nonnegative(2, r2_per_m)}) {
    if (!message.empty()) return message;
  }
  if (!(force_limit_mps2 > 0.0) || std::isnan(force_limit_mps2))
    return prefix + ".max_force = " + format(force_limit_mps2) +
           ": must be > 0 (per unit effective mass, m/s^2; omit it for no limit)";
  if (!(max_speed_mps > 0.0) || std::isnan(max_speed_mps))
    return prefix + ".max_speed = " + format(max_speed_mps) + ": must be > 0 (m/s)";
  if (!(std::isfinite(rotating_mass_factor) && rotating_mass_factor >= 0.0))
    return prefix + ".rho = " + format(rotating_mass_factor) + ": must be finite and >= 0";
  if (!(std::isfinite(mass_kg) && mass_kg >= 0.0))
    return prefix + ".mass = " + format(mass_kg) + ": must be finite and >= 0 (0: not given)";
  if (!(r1_per_s + r2_per_m > 0.0)) {
    return prefix + ".resistance[1] + " + prefix + ".resistance[2] = " +
           format(r1_per_s + r2_per_m) +
           ": must be > 0 (resistance must grow with speed for a finite top speed)";
  }
  return {};
}

}  // namespace ttsep
