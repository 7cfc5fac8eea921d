#pragma once
// Internal to the inner solver: LU with partial pivoting of a banded matrix, the Newton
// Jacobian of a chain of blocks (a block's rows reach one unknown back and five ahead, so
// at most three sub- and three super-diagonals). Row exchanges widen the upper band by the
// lower one and fill nothing else: the work is linear in the size, against the general
// sparse LU's supernodal bookkeeping, which cost more than the banded elimination itself.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace ttsep::detail {

class BandedLU {
 public:
  // Factorises the n x n matrix with these entries (repeated ones summed); false when it is
  // singular (a zero pivot) or an entry is not finite.
  bool factorize(int n, const std::vector<Eigen::Triplet<double>>& entries);
  // x = A^-1 b, in place.
  void solve(Eigen::VectorXd& b) const;

 private:
  // Row i holds the columns i - kl_ .. i + kl_ + ku_ (the upper band after exchanges).
  double& at(int i, int j) { return band_[static_cast<size_t>(i) * width_ + (j - i + kl_)]; }
  double at(int i, int j) const { return band_[static_cast<size_t>(i) * width_ + (j - i + kl_)]; }

  int n_ = 0, kl_ = 0, ku_ = 0, width_ = 1, lower_stride_ = 1;
  std::vector<double> band_;
  std::vector<double> lower_;  // the multipliers of column k: rows k + 1 .. k + kl_
  std::vector<int> pivot_;     // the row exchanged with row k at step k
};

}  // namespace ttsep::detail
