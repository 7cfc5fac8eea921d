#pragma once
// The timetable seam of a fleet (docs/fleet.md §1): the one owner of the map from the free
// appointed times x to every train's time windows, and of its derivative.
//
// Pair p (trains p and p+1, p = 0..k-2) has appointed times s^p_0 .. s^p_{n+1}: s^p_0 = depart
// of train p, s^p_1 = depart of train p+1, s^p_n = arrival of train p, s^p_{n+1} = arrival of
// train p+1 (fixed), s^p_2 .. s^p_{n-1} free. Train p must have passed x_j by s^p_j, train p+1
// may pass x_{j-1} (enter section j) only from s^p_j on. So train i has latest times from pair
// i (if i < k-1) and earliest times from pair i-1 (if i > 0):
//   latest_i(x_j) = s^i_j,  earliest_i(x_j) = s^{i-1}_{j+1}   (j = 1..n-1).
// x lists the pairs in order, each pair's free times in signal order: x[p (n-2) + j - 2] = s^p_j.
// "All times" is the concatenation of every pair's s^p_0 .. s^p_{n+1} (for two trains: s).
//
// Each free time enters exactly two windows with coefficient 1, so
//   dJ/dx(p, j) = dJ_p/d(latest at x_j) + dJ_{p+1}/d(earliest at x_{j-1}).

#include <array>
#include <string>
#include <vector>

#include "inner/strategy.hpp"
#include "inner/time_windows.hpp"

namespace ttsep::outer {

// One non-zero of d(windows)/dx: train `train`'s `bound` at signal `signal` (coefficient 1).
struct WindowEntry {
  int train = 0;
  BoundKind bound = BoundKind::kLatest;
  int signal = 0;
};

class Timetable {
 public:
  Timetable() = default;
  // depart_s[i], arrive_s[i] of each train in running order (k = depart_s.size() >= 2).
  Timetable(int n_sections, std::vector<double> depart_s, std::vector<double> arrive_s);

  int n_sections() const { return n_; }
  int n_trains() const { return static_cast<int>(depart_s_.size()); }
  int n_pairs() const { return n_trains() - 1; }
  int free_per_pair() const { return n_ >= 2 ? n_ - 2 : 0; }
  int n_free() const { return n_pairs() * free_per_pair(); }
  int times_per_pair() const { return n_ + 2; }

  // Free time i is s^p_j with p = pair_of(i), j = signal_of(i); free_index is the inverse.
  int pair_of(int i) const { return i / free_per_pair(); }
  int signal_of(int i) const { return i % free_per_pair() + 2; }
  int free_index(int pair, int j) const { return pair * free_per_pair() + j - 2; }
  // Is free time i - 1 the previous time of the same pair (the two are ordered)?
  bool ordered_after_previous(int i) const { return i > 0 && signal_of(i) > 2; }

  // Every pair's times from x (fixed ones from the fleet), concatenated; and back.
  std::vector<double> all_times(const std::vector<double>& x) const;
  std::vector<double> free_times(const std::vector<double>& all) const;
  std::vector<std::vector<double>> split_pairs(const std::vector<double>& all) const;
  std::vector<double> join_pairs(const std::vector<std::vector<double>>& pairs) const;
  // The fixed entries of `all` must equal the fleet's (empty) or a message naming pair and s_j.
  std::string check_fixed(const std::vector<double>& all, double tolerance_s) const;

  // Train i's windows at all times `all` (the fixed ones taken from `all` as given).
  TimeWindows windows(int train, const std::vector<double>& all) const;
  // The two windows free time i enters, and the two trains it touches (p and p + 1).
  std::array<WindowEntry, 2> entries(int i) const;
  std::array<int, 2> trains_of(int i) const { return {pair_of(i), pair_of(i) + 1}; }
  // dJ/dx = sum over trains of (dw_i/dx)^T dJ_i/dw_i (strategies in running order).
  std::vector<double> gradient(const std::vector<const Strategy*>& trains) const;
  // The sensitivity of one entry (0 when the strategy's vectors are short).
  static double sensitivity(const Strategy& s, const WindowEntry& e);

 private:
  int n_ = 0;
  std::vector<double> depart_s_, arrive_s_;
};

}  // namespace ttsep::outer
