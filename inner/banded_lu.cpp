#include "inner/banded_lu.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ttsep::detail {

// row(i)[j] is entry (i, j) for j in i - kl_ .. i + kl_ + ku_: a row's entries are contiguous
// and its pointer is offset by its first column, so that the elimination indexes by column.

bool BandedLU::factorize(int n, const std::vector<Eigen::Triplet<double>>& entries) {
  BandMatrix a;
  a.reset(n);
  for (const auto& e : entries) {
    if (!BandMatrix::in_band(e.row(), e.col())) return false;
    a.add(e.row(), e.col(), e.value());
  }
  return factorize(a);
}

bool BandedLU::factorize(const BandMatrix& a) {
  if (!a.all_finite()) return false;
  const int n = a.size();
  n_ = n;
  // Every entry of band_ and pivot_ is written below, and the multipliers that solve()
  // reads: no clearing.
  band_.resize(static_cast<size_t>(n) * kWidth);
  lower_.resize(static_cast<size_t>(n) * kl_);
  pivot_.resize(n);
  // The matrix's band fills columns i - kl_ .. i + ku_ of each row; the widened upper band
  // starts at zero.
  for (int i = 0; i < n; ++i) {
    const double* src = a.row(i);
    double* dst = band_.data() + static_cast<size_t>(i) * kWidth;
    for (int k = 0; k < BandMatrix::kWidth; ++k) dst[k] = src[k];
    for (int k = BandMatrix::kWidth; k < kWidth; ++k) dst[k] = 0.0;
  }
  constexpr int upper = kl_ + ku_;
  for (int k = 0; k < n; ++k) {
    const int last_row = std::min(n - 1, k + kl_);
    int p = k;
    for (int i = k + 1; i <= last_row; ++i) {
      if (std::abs(row(i)[k]) > std::abs(row(p)[k])) p = i;
    }
    pivot_[k] = p;
    double* rk = row(k);
    const double pivot = row(p)[k];
    if (pivot == 0.0 || !std::isfinite(pivot)) return false;
    const int last_col = std::min(n - 1, k + upper);
    if (p != k) {
      double* rp = row(p);
      for (int j = k; j <= last_col; ++j) std::swap(rk[j], rp[j]);
    }
    double* lk = lower_.data() + static_cast<size_t>(k) * kl_;
    for (int i = k + 1; i <= last_row; ++i) {
      double* ri = row(i);
      const double l = ri[k] / pivot;
      lk[i - k - 1] = l;
      ri[k] = 0.0;
      if (l == 0.0) continue;
      for (int j = k + 1; j <= last_col; ++j) ri[j] -= l * rk[j];
    }
  }
  return true;
}

void BandedLU::solve(Eigen::VectorXd& b) const {
  const int n = n_;
  double* x = b.data();
  for (int k = 0; k < n; ++k) {
    if (pivot_[k] != k) std::swap(x[k], x[pivot_[k]]);
    const int last_row = std::min(n - 1, k + kl_);
    const double* lk = lower_.data() + static_cast<size_t>(k) * kl_;
    const double xk = x[k];
    for (int i = k + 1; i <= last_row; ++i) x[i] -= lk[i - k - 1] * xk;
  }
  constexpr int upper = kl_ + ku_;
  for (int k = n - 1; k >= 0; --k) {
    const double* rk = row(k);
    double s = x[k];
    const int last_col = std::min(n - 1, k + upper);
    for (int j = k + 1; j <= last_col; ++j) s -= rk[j] * x[j];
    x[k] = s / rk[k];
  }
}

}  // namespace ttsep::detail
