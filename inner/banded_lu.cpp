#include "inner/banded_lu.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ttsep::detail {

bool BandedLU::factorize(int n, const std::vector<Eigen::Triplet<double>>& entries) {
  n_ = n;
  kl_ = ku_ = 0;
  for (const auto& e : entries) {
    if (!std::isfinite(e.value())) return false;
    kl_ = std::max(kl_, e.row() - e.col());
    ku_ = std::max(ku_, e.col() - e.row());
  }
  width_ = 2 * kl_ + ku_ + 1;
  band_.assign(static_cast<size_t>(n) * width_, 0.0);
  lower_stride_ = std::max(kl_, 1);
  lower_.assign(static_cast<size_t>(n) * lower_stride_, 0.0);
  pivot_.assign(n, 0);
  for (const auto& e : entries) at(e.row(), e.col()) += e.value();
  const int upper = kl_ + ku_;
  for (int k = 0; k < n; ++k) {
    const int last_row = std::min(n - 1, k + kl_);
    int p = k;
    for (int i = k + 1; i <= last_row; ++i) {
      if (std::abs(at(i, k)) > std::abs(at(p, k))) p = i;
    }
    pivot_[k] = p;
    const double pivot = at(p, k);
    if (pivot == 0.0 || !std::isfinite(pivot)) return false;
    const int last_col = std::min(n - 1, k + upper);
    if (p != k) {
      for (int j = k; j <= last_col; ++j) std::swap(at(k, j), at(p, j));
    }
    for (int i = k + 1; i <= last_row; ++i) {
      const double l = at(i, k) / pivot;
      lower_[static_cast<size_t>(k) * lower_stride_ + (i - k - 1)] = l;
      at(i, k) = 0.0;
      if (l == 0.0) continue;
      for (int j = k + 1; j <= last_col; ++j) at(i, j) -= l * at(k, j);
    }
  }
  return true;
}

void BandedLU::solve(Eigen::VectorXd& b) const {
  const int n = n_;
  for (int k = 0; k < n; ++k) {
    if (pivot_[k] != k) std::swap(b[k], b[pivot_[k]]);
    const int last_row = std::min(n - 1, k + kl_);
    for (int i = k + 1; i <= last_row; ++i)
      b[i] -= lower_[static_cast<size_t>(k) * lower_stride_ + (i - k - 1)] * b[k];
  }
  const int upper = kl_ + ku_;
  for (int k = n - 1; k >= 0; --k) {
    double s = b[k];
    const int last_col = std::min(n - 1, k + upper);
    for (int j = k + 1; j <= last_col; ++j) s -= at(k, j) * b[j];
    b[k] = s / at(k, k);
  }
}

}  // namespace ttsep::detail
