#include "inner/track.hpp"

#include <charconv>
#include <cmath>

namespace ttsep {

namespace {

std::string format(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace

std::string Track::validate(const std::string& prefix) const {
  const auto& x = signals_m;
  if (x.size() < 2) {
    return prefix + ": needs at least 2 signals, got " + std::to_string(x.size());
  }
  auto name = [&](std::size_t i) { return prefix + "[" + std::to_string(i) + "]"; };
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) return name(i) + " = " + format(x[i]) + ": must be finite";
  }
  if (x[0] != 0.0) return name(0) + " = " + format(x[0]) + ": the first signal must be at 0";
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (!(x[i] > x[i - 1])) {
      return name(i) + " = " + format(x[i]) + " is not greater than " + name(i - 1) + " = " +
             format(x[i - 1]);
    }
  }
  // The profiles' field names: siblings of the signals' ("track.signals" -> "track.gradient").
  const std::string base = prefix.size() > 8 && prefix.compare(prefix.size() - 8, 8, ".signals") == 0
                               ? prefix.substr(0, prefix.size() - 8)
                               : std::string("track");
  auto check_positions = [&](const std::string& field, auto const& rows) -> std::string {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::string at = base + "." + field + "[" + std::to_string(i) + "]";
      const double s = rows[i].start_m;
      if (!std::isfinite(s)) return at + " position = " + format(s) + ": must be finite";
      if (i == 0 && s != x.front())
        return at + " position = " + format(s) + ": the first row must be at x_0 = 0";
      if (s < x.front() || s >= x.back())
        return at + " position = " + format(s) + ": outside the line [0, " + format(x.back()) +
               ")";
      if (i > 0 && !(s > rows[i - 1].start_m))
        return at + " position = " + format(s) + " is not greater than the previous row's " +
               format(rows[i - 1].start_m) + " (rows must be sorted and must not overlap)";
    }
    return {};
  };
  if (auto e = check_positions("gradient", gradients); !e.empty()) return e;
  for (std::size_t i = 0; i < gradients.size(); ++i) {
    const double g = gradients[i].permille;
    // 1000 per mille is a 45-degree slope: far beyond any railway, a unit mistake.
    if (!std::isfinite(g) || std::abs(g) > 1000.0)
      return base + ".gradient[" + std::to_string(i) + "] per mille = " + format(g) +
             ": must be finite and within [-1000, 1000]";
  }
  if (auto e = check_positions("speed_limit", speed_limits); !e.empty()) return e;
  for (std::size_t i = 0; i < speed_limits.size(); ++i) {
    const double v = speed_limits[i].limit_mps;
    if (!(v > 0.0) || std::isnan(v))
      return base + ".speed_limit[" + std::to_string(i) + "] = " + format(v) +
             " m/s: must be > 0";
  }
  return {};
}

bool Track::has_speed_limits() const {
  for (const auto& l : speed_limits)
    if (std::isfinite(l.limit_mps)) return true;
  return false;
}

bool Track::is_level() const {
  for (const auto& g : gradients)
    if (g.permille != 0.0) return false;
  return true;
}

namespace {

// The row in force just after x_m: the last one starting at or before it.
template <class Rows>
const typename Rows::value_type* row_at(const Rows& rows, double x_m) {
  const typename Rows::value_type* found = nullptr;
  for (const auto& r : rows) {
    if (r.start_m > x_m) break;
    found = &r;
  }
  return found;
}

}  // namespace

double Track::permille_at(double x_m) const {
  const auto* r = row_at(gradients, x_m);
  return r ? r->permille : 0.0;
}

double Track::speed_limit_mps_at(double x_m) const {
  const auto* r = row_at(speed_limits, x_m);
  return r ? r->limit_mps : std::numeric_limits<double>::infinity();
}

}  // namespace ttsep
