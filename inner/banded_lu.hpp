#pragma once
// Internal to the inner solver: LU with partial pivoting of a banded matrix, the Newton
// Jacobian of a chain of blocks (a block's rows reach one unknown back and five ahead, so
// at most three sub- and three super-diagonals: BandMatrix). Row exchanges widen the upper
// band by the lower one and fill nothing else: the work is linear in the size, against the
// general sparse LU's supernodal bookkeeping, which cost more than the banded elimination
// itself.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "inner/band_matrix.hpp"

namespace ttsep::detail {

class BandedLU {
 public:
  // Factorises the matrix; false when it is singular (a zero pivot) or an entry is not finite.
  bool factorize(const BandMatrix& a);
  // The same for the n x n matrix with these entries (repeated ones summed), which must lie
  // in BandMatrix's band (false otherwise).
  bool factorize(int n, const std::vector<Eigen::Triplet<double>>& entries);
  // x = A^-1 b, in place.
  void solve(Eigen::VectorXd& b) const;

 private:
  static constexpr int kl_ = BandMatrix::kLower, ku_ = BandMatrix::kUpper;
  // Row i holds the columns i - kl_ .. i + kl_ + ku_ (the upper band after exchanges).
  static constexpr int kWidth = 2 * kl_ + ku_ + 1;
  double* row(int i) { return band_.data() + static_cast<size_t>(i) * kWidth + kl_ - i; }
  const double* row(int i) const { return band_.data() + static_cast<size_t>(i) * kWidth + kl_ - i; }

  int n_ = 0;
  std::vector<double> band_;
  std::vector<double> lower_;  // the multipliers of column k: rows k + 1 .. k + kl_
  std::vector<int> pivot_;     // the row exchanged with row k at step k
};

}  // namespace ttsep::detail
