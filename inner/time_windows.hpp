#pragma once
// Timetable constraints of one train: departs x_0 at rest at depart_s, arrives at x_n at rest
// at exactly arrive_s, and passes each intermediate signal j inside [earliest_s[j], latest_s[j]].
// An absent side is -inf / +inf. Entries 0 and n are ignored (the ends are fixed times).

#include <limits>
#include <string>
#include <vector>

namespace ttsep {

enum class BoundKind { kEarliest, kLatest, kArrival };
const char* to_string(BoundKind kind);

struct TimeWindows {
  double depart_s = 0.0;
  double arrive_s = 0.0;
  std::vector<double> earliest_s;  // size n+1
  std::vector<double> latest_s;    // size n+1

  static constexpr double kNone = std::numeric_limits<double>::infinity();

  // No intermediate constraints (the train alone on the line).
  static TimeWindows unconstrained(int n_sections, double depart_s, double arrive_s);
  // The seed's leading train: t(x_j) <= s_j for j = 1..n-1, arrival s_n.
  static TimeWindows leader(const std::vector<double>& s);
  // The seed's following train: t(x_j) >= s_{j+1} for j = 1..n-1, departs s_1, arrives s_{n+1}.
  static TimeWindows follower(const std::vector<double>& s);

  bool has_earliest(int j) const { return earliest_s[j] > -kNone; }
  bool has_latest(int j) const { return latest_s[j] < kNone; }
  std::string validate(int n_sections, const std::string& prefix = "windows") const;
};

}  // namespace ttsep
