#pragma once
// Internal to the inner solver: LU with full pivoting of a small dense matrix (the Newton
// Jacobian of a short chain of blocks), the algorithm and rank test of Eigen's FullPivLU
// (the largest entry of the remaining corner as pivot, first in column-major order on a tie;
// invertible when every pivot exceeds n * epsilon times the largest one). Its storage is
// kept between factorisations: Eigen's dynamic-size FullPivLU cost more in its per-step
// bookkeeping and allocation than the elimination of 5-8 unknowns itself.

#include <Eigen/Core>
#include <vector>

#include "inner/band_matrix.hpp"

namespace ttsep::detail {

class DenseLU {
 public:
  // Factorises the band matrix as a dense one; false when it is not invertible by the rank
  // test above or an entry is not finite.
  bool factorize(const BandMatrix& a);
  // x = A^-1 b, in place (after a successful factorize).
  void solve(Eigen::VectorXd& b) const;
  int size() const { return n_; }

 private:
  double& at(int r, int c) { return lu_[static_cast<size_t>(c) * n_ + r]; }
  double at(int r, int c) const { return lu_[static_cast<size_t>(c) * n_ + r]; }
  int n_ = 0;
  std::vector<double> lu_;  // column-major
  std::vector<int> row_swap_, col_swap_;
};

}  // namespace ttsep::detail
