#pragma once
// Internal to the inner solver: the storage of the Newton Jacobian of a chain of blocks, a
// square matrix with three sub- and three super-diagonals (block b's rows reach u_{b-1}
// back and u_{b+1} ahead: docs/inner-solver.md "Unknowns and equations"). Entries are
// written in place, where a list of (row, column, value) triplets cost more to build and
// to scatter than the elimination itself on long chains.

#include <cmath>
#include <utility>
#include <vector>

namespace ttsep::detail {

class BandMatrix {
 public:
  static constexpr int kLower = 3, kUpper = 3, kWidth = kLower + kUpper + 1;

  // n x n, all zero.
  void reset(int n) {
    n_ = n;
    values_.assign(static_cast<size_t>(n) * kWidth, 0.0);
  }
  void reserve(int n) { values_.reserve(static_cast<size_t>(n) * kWidth); }
  int size() const { return n_; }
  static bool in_band(int row, int col) { return col - row >= -kLower && col - row <= kUpper; }
  // Adds to entry (row, col), which must lie in the band (repeated entries are summed).
  void add(int row, int col, double value) { values_[index(row, col)] += value; }
  double at(int row, int col) const { return values_[index(row, col)]; }
  // Row r's entries from column r - kLower on (kWidth of them; those outside the matrix are 0).
  const double* row(int r) const { return values_.data() + static_cast<size_t>(r) * kWidth; }
  bool all_finite() const {
    for (double v : values_) {
      if (!std::isfinite(v)) return false;
    }
    return true;
  }
  // f(row, col, value) for every entry of the band inside the matrix (zeros too).
  template <class F>
  void for_each(F f) const {
    for (int r = 0; r < n_; ++r) {
      for (int c = r - kLower; c <= r + kUpper; ++c) {
        if (c >= 0 && c < n_) f(r, c, at(r, c));
      }
    }
  }
  void swap(BandMatrix& other) {
    std::swap(n_, other.n_);
    values_.swap(other.values_);
  }

 private:
  static size_t index(int row, int col) {
    return static_cast<size_t>(row) * kWidth + static_cast<size_t>(col - row + kLower);
  }
  int n_ = 0;
  std::vector<double> values_;
};

}  // namespace ttsep::detail
