#pragma once
// A line: signals at x_0 = 0 < x_1 < ... < x_n (metres), and optionally a piecewise-constant
// gradient and piecewise-constant speed limits (docs/real-lines.md). With neither it is the
// level track of the seed, and every result is today's.

#include <limits>
#include <string>
#include <vector>

namespace ttsep {

// The gradient from start_m on, until the next change or the end of the line.
struct GradientChange {
  double start_m = 0.0;
  double permille = 0.0;  // uphill positive
  bool operator==(const GradientChange&) const = default;
};

// The speed limit from start_m on, until the next change or the end of the line.
struct SpeedLimitChange {
  double start_m = 0.0;
  double limit_mps = std::numeric_limits<double>::infinity();  // > 0; +inf: no limit
  bool operator==(const SpeedLimitChange&) const = default;
};

struct Track {
  std::vector<double> signals_m;
  // Empty: level. Otherwise the first change is at x_0 = 0 and the positions increase strictly
  // inside [0, x_n).
  std::vector<GradientChange> gradients;
  // Empty: no limit. The same rules for the positions.
  std::vector<SpeedLimitChange> speed_limits;

  int n_sections() const { return static_cast<int>(signals_m.size()) - 1; }
  double length_m() const { return signals_m.back() - signals_m.front(); }
  // Every gradient 0.
  bool is_level() const;
  // Some limit is finite.
  bool has_speed_limits() const;
  // The gradient (per mille) and the limit (m/s, +inf where none) that hold just after x_m.
  double permille_at(double x_m) const;
  double speed_limit_mps_at(double x_m) const;
  // Empty when valid, otherwise a message naming the field and value. The profiles are
  // named prefix's sibling fields "track.gradient" and "track.speed_limit".
  std::string validate(const std::string& prefix = "track.signals") const;
};

}  // namespace ttsep
