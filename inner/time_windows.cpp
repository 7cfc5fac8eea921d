#include "inner/time_windows.hpp"

#include <charconv>
#include <cmath>

namespace ttsep {

namespace {

std::string format(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

const char* to_string(BoundKind kind) {
  switch (kind) {
    case BoundKind::kEarliest:
      return "earliest";
    case BoundKind::kLatest:
      return "latest";
    case BoundKind::kArrival:
      return "arrival";
  }
  return "unknown";
}

TimeWindows TimeWindows::unconstrained(int n_sections, double depart_s, double arrive_s) {
  TimeWindows w;
  w.depart_s = depart_s;
  w.arrive_s = arrive_s;
  const std::size_t size = n_sections > 0 ? static_cast<std::size_t>(n_sections) + 1 : 1;
  w.earliest_s.assign(size, -kNone);
  w.latest_s.assign(size, kNone);
  return w;
}

TimeWindows TimeWindows::leader(const std::vector<double>& s) {
  // s_0 .. s_n: departs s_0, t(x_j) <= s_j (j = 1..n-1), arrives s_n.
  const int n = static_cast<int>(s.size()) - 1;
  TimeWindows w = unconstrained(n, s.empty() ? kNaN : s.front(), s.size() < 2 ? kNaN : s.back());
  for (int j = 1; j < n; ++j) w.latest_s[j] = s[j];
  return w;
}

TimeWindows TimeWindows::follower(const std::vector<double>& s) {
  // s_0 .. s_{n+1}: departs s_1, t(x_j) >= s_{j+1} (j = 1..n-1), arrives s_{n+1}.
  const int n = static_cast<int>(s.size()) - 2;
  TimeWindows w = unconstrained(n, s.size() < 2 ? kNaN : s[1], s.size() < 3 ? kNaN : s.back());
  for (int j = 1; j < n; ++j) w.earliest_s[j] = s[j + 1];
  return w;
}

std::string TimeWindows::validate(int n_sections, const std::string& prefix) const {
  if (n_sections < 1) {
    return prefix + ": the track has " + std::to_string(n_sections) +
           " sections, at least 1 is needed";
  }
  const std::size_t size = static_cast<std::size_t>(n_sections) + 1;
  if (earliest_s.size() != size) {
    return prefix + ".earliest_s has size " + std::to_string(earliest_s.size()) + ", expected " +
           std::to_string(size) + " (sections + 1)";
  }
  if (latest_s.size() != size) {
    return prefix + ".latest_s has size " + std::to_string(latest_s.size()) + ", expected " +
           std::to_string(size) + " (sections + 1)";
  }
  if (!std::isfinite(depart_s)) {
    return prefix + ".depart_s = " + format(depart_s) + ": must be finite";
  }
  if (!std::isfinite(arrive_s)) {
    return prefix + ".arrive_s = " + format(arrive_s) + ": must be finite";
  }
  if (!(arrive_s > depart_s)) {
    return prefix + ".arrive_s = " + format(arrive_s) + " is not after " + prefix +
           ".depart_s = " + format(depart_s);
  }
  // Entries 0 and n are ignored (the ends are fixed times).
  // The names are built only for a message: this runs on every solve of an outer search.
  for (int j = 1; j < n_sections; ++j) {
    auto lo = [&] { return prefix + ".earliest_s[" + std::to_string(j) + "]"; };
    auto hi = [&] { return prefix + ".latest_s[" + std::to_string(j) + "]"; };
    const double e = earliest_s[j], l = latest_s[j];
    if (std::isnan(e)) return lo() + " = nan: must be a time or -inf (none)";
    if (std::isnan(l)) return hi() + " = nan: must be a time or +inf (none)";
    if (e == kNone) return lo() + " = inf: must be a time or -inf (none)";
    if (l == -kNone) return hi() + " = -inf: must be a time or +inf (none)";
    if (e > l) return lo() + " = " + format(e) + " is greater than " + hi() + " = " + format(l);
  }
  return {};
}

}  // namespace ttsep
