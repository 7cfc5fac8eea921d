#include "outer/timetable.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace ttsep::outer {

namespace {

double at(const std::vector<double>& v, std::size_t i) {
  return i < v.size() ? v[i] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

Timetable::Timetable(int n_sections, std::vector<double> depart_s, std::vector<double> arrive_s)
    : n_(n_sections), depart_s_(std::move(depart_s)), arrive_s_(std::move(arrive_s)) {}

std::vector<double> Timetable::all_times(const std::vector<double>& x) const {
  const int per = times_per_pair();
  std::vector<double> all(static_cast<std::size_t>(n_pairs() * per), 0.0);
  for (int p = 0; p < n_pairs(); ++p) {
    double* s = all.data() + static_cast<std::ptrdiff_t>(p) * per;
    s[0] = depart_s_[static_cast<std::size_t>(p)];
    s[1] = depart_s_[static_cast<std::size_t>(p) + 1];
    for (int j = 2; j <= n_ - 1; ++j) {
      const std::size_t i = static_cast<std::size_t>(free_index(p, j));
      s[j] = i < x.size() ? x[i] : 0.0;
    }
    s[n_] = arrive_s_[static_cast<std::size_t>(p)];
    s[n_ + 1] = arrive_s_[static_cast<std::size_t>(p) + 1];
  }
  return all;
}

std::vector<double> Timetable::free_times(const std::vector<double>& all) const {
  std::vector<double> x;
  x.reserve(static_cast<std::size_t>(n_free()));
  for (int p = 0; p < n_pairs(); ++p) {
    for (int j = 2; j <= n_ - 1; ++j) {
      const std::size_t k = static_cast<std::size_t>(p * times_per_pair() + j);
      x.push_back(k < all.size() ? all[k] : 0.0);
    }
  }
  return x;
}

std::vector<std::vector<double>> Timetable::split_pairs(const std::vector<double>& all) const {
  std::vector<std::vector<double>> pairs;
  const std::size_t per = static_cast<std::size_t>(times_per_pair());
  for (std::size_t p = 0; p < static_cast<std::size_t>(n_pairs()) && (p + 1) * per <= all.size(); ++p) {
    pairs.emplace_back(all.begin() + static_cast<std::ptrdiff_t>(p * per),
                       all.begin() + static_cast<std::ptrdiff_t>((p + 1) * per));
  }
  return pairs;
}

std::vector<double> Timetable::join_pairs(const std::vector<std::vector<double>>& pairs) const {
  std::vector<double> all;
  for (const std::vector<double>& s : pairs) all.insert(all.end(), s.begin(), s.end());
  return all;
}

std::string Timetable::check_fixed(const std::vector<double>& all, double tolerance_s) const {
  const std::vector<double> fixed = all_times({});
  if (all.size() != fixed.size()) {
    return "the timetable has " + std::to_string(all.size()) + " times, expected " +
           std::to_string(fixed.size()) + " (" + std::to_string(n_pairs()) + " pairs of " +
           std::to_string(times_per_pair()) + ")";
  }
  for (int p = 0; p < n_pairs(); ++p) {
    for (int j : {0, 1, n_, n_ + 1}) {
      const std::size_t k = static_cast<std::size_t>(p * times_per_pair() + j);
      if (!(std::abs(all[k] - fixed[k]) <= tolerance_s)) {
        return "pair " + std::to_string(p) + " s_" + std::to_string(j) + " = " +
               std::to_string(all[k]) + " must equal " + std::to_string(fixed[k]);
      }
    }
  }
  return {};
}

TimeWindows Timetable::windows(int train, const std::vector<double>& all) const {
  const int per = times_per_pair();
  const std::size_t ahead = static_cast<std::size_t>(train) * static_cast<std::size_t>(per);  // pair i
  const std::size_t behind = ahead - static_cast<std::size_t>(per);                            // pair i-1
  const bool has_ahead = train < n_pairs();  // train i leads pair i
  const bool has_behind = train > 0;         // train i follows in pair i-1
  // The fixed ends from the pair where the train is first named, as the two-train windows do:
  // the leader's from s_0, s_n; the follower's from s_1, s_{n+1}.
  const double depart = has_behind ? at(all, behind + 1) : at(all, ahead + 0);
  const double arrive = has_behind ? at(all, behind + static_cast<std::size_t>(n_) + 1)
                                   : at(all, ahead + static_cast<std::size_t>(n_));
  TimeWindows w = TimeWindows::unconstrained(n_, depart, arrive);
  for (int j = 1; j < n_; ++j) {
    if (has_ahead) w.latest_s[static_cast<std::size_t>(j)] = at(all, ahead + static_cast<std::size_t>(j));
    if (has_behind) w.earliest_s[static_cast<std::size_t>(j)] = at(all, behind + static_cast<std::size_t>(j) + 1);
  }
  return w;
}

std::array<WindowEntry, 2> Timetable::entries(int i) const {
  const int p = pair_of(i), j = signal_of(i);
  return {WindowEntry{p, BoundKind::kLatest, j}, WindowEntry{p + 1, BoundKind::kEarliest, j - 1}};
}

double Timetable::sensitivity(const Strategy& s, const WindowEntry& e) {
  const std::vector<double>& d =
      e.bound == BoundKind::kLatest ? s.d_energy_d_latest : s.d_energy_d_earliest;
  return e.signal >= 0 && static_cast<std::size_t>(e.signal) < d.size() ? d[static_cast<std::size_t>(e.signal)]
                                                                       : 0.0;
}

std::vector<double> Timetable::gradient(const std::vector<const Strategy*>& trains) const {
  std::vector<double> g(static_cast<std::size_t>(n_free()), 0.0);
  for (int i = 0; i < n_free(); ++i) {
    const std::array<WindowEntry, 2> e = entries(i);
    // Summed in this order (the leader's term first), as the two-train gradient always was.
    g[static_cast<std::size_t>(i)] = sensitivity(*trains[static_cast<std::size_t>(e[0].train)], e[0]) +
                                     sensitivity(*trains[static_cast<std::size_t>(e[1].train)], e[1]);
  }
  return g;
}

}  // namespace ttsep::outer
