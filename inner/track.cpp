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
  return {};
}

}  // namespace ttsep
