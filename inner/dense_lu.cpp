#include "inner/dense_lu.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ttsep::detail {

namespace {

// The factorisation and the solve for a size N known at compile time (N = 0: n at run
// time). The sizes of chains of one to four blocks (2, 5, 8, 11 unknowns) are instantiated:
// with the trip counts fixed the compiler unrolls the short loops that dominate there. The
// operations and their order are the same for every N, so are the bits.
template <int N>
bool factorize_n(const BandMatrix& a, int n_run, double* lu, int* row_swap, int* col_swap) {
  const int n = N > 0 ? N : n_run;
  auto col = [&](int c) { return lu + static_cast<size_t>(c) * n; };
  // The band's rows into the dense columns.
  bool finite = true;
  for (int r = 0; r < n; ++r) {
    const double* band = a.row(r);
    const int c0 = std::max(0, r - BandMatrix::kLower), c1 = std::min(n - 1, r + BandMatrix::kUpper);
    for (int c = c0; c <= c1; ++c) {
      const double v = band[c - r + BandMatrix::kLower];
      col(c)[r] = v;
      finite = finite && std::isfinite(v);
    }
  }
  if (!finite) return false;
  double max_pivot = 0.0;
  // With the size known, each column's largest entry below the pivot row (and its first row
  // holding it) is taken while the elimination writes the column, for the next step's
  // search: the same pivots without a second sweep over the corner.
  constexpr bool kFused = N > 0;
  double col_max[N > 0 ? N : 1];
  int col_row[N > 0 ? N : 1];
  for (int k = 0; k < n; ++k) {
    // The largest entry of the corner k.., k.., the first in column-major order on a tie:
    // the first column holding the largest, and its first row holding it.
    double biggest = -1.0;
    int pc = k, pr = k;
    if (kFused && k > 0) {
      for (int c = k; c < n; ++c) {
        if (col_max[c] > biggest) {
          biggest = col_max[c];
          pc = c;
          pr = col_row[c];
        }
      }
    } else {
      for (int c = k; c < n; ++c) {
        const double* cc = col(c);
        double m = -1.0;
        int rm = k;
        for (int r = k; r < n; ++r) {
          const double v = std::abs(cc[r]);
          rm = v > m ? r : rm;
          m = v > m ? v : m;
        }
        if (m > biggest) {
          biggest = m;
          pc = c;
          pr = rm;
        }
      }
    }
    // A zero corner: rank k < n.
    if (!(biggest > 0.0)) return false;
    if (biggest > max_pivot) max_pivot = biggest;
    row_swap[k] = pr;
    col_swap[k] = pc;
    if (pr != k) {
      for (int c = 0; c < n; ++c) std::swap(col(c)[k], col(c)[pr]);
    }
    if (pc != k) {
      double* x = col(k);
      double* y = col(pc);
      for (int r = 0; r < n; ++r) std::swap(x[r], y[r]);
    }
    double* ck = col(k);
    const double pivot = ck[k];
    for (int r = k + 1; r < n; ++r) ck[r] /= pivot;
    for (int c = k + 1; c < n; ++c) {
      double* cc = col(c);
      const double ukc = cc[k];
      if (kFused) {
        double m = -1.0;
        int rm = k + 1;
        for (int r = k + 1; r < n; ++r) {
          cc[r] -= ck[r] * ukc;
          const double v = std::abs(cc[r]);
          rm = v > m ? r : rm;
          m = v > m ? v : m;
        }
        col_max[c] = m;
        col_row[c] = rm;
      } else {
        for (int r = k + 1; r < n; ++r) cc[r] -= ck[r] * ukc;
      }
    }
  }
  // Eigen's default threshold for the rank: n epsilon times the largest pivot.
  const double threshold = max_pivot * static_cast<double>(n) * std::numeric_limits<double>::epsilon();
  for (int k = 0; k < n; ++k) {
    if (!(std::abs(col(k)[k]) > threshold)) return false;
  }
  return true;
}

template <int N>
void solve_n(int n_run, const double* lu, const int* row_swap, const int* col_swap, double* x) {
  const int n = N > 0 ? N : n_run;
  auto at = [&](int r, int c) { return lu[static_cast<size_t>(c) * n + r]; };
  // The exchanges unconditionally (one of an entry with itself changes nothing): a branch
  // on each costs more in mispredictions than the moves.
  for (int k = 0; k < n; ++k) std::swap(x[k], x[row_swap[k]]);
  // Unit lower, then upper triangle, row by row: each entry takes the products in the
  // order a column sweep takes them, so the bits are the same, but it is
  // accumulated in a register instead of being stored and reloaded after every product
  // (the latency of that chain is most of a solve of 5-8 unknowns).
  for (int r = 1; r < n; ++r) {
    double acc = x[r];
    for (int c = 0; c < r; ++c) acc -= at(r, c) * x[c];
    x[r] = acc;
  }
  for (int r = n - 1; r >= 0; --r) {
    double acc = x[r];
    for (int c = n - 1; c > r; --c) acc -= at(r, c) * x[c];
    x[r] = acc / at(r, r);
  }
  // Undo the column exchanges: x = Q y with Q = T_0 T_1 ... T_{n-1}.
  for (int k = n - 1; k >= 0; --k) std::swap(x[k], x[col_swap[k]]);
}

}  // namespace

bool DenseLU::factorize(const BandMatrix& a) {
  const int n = a.size();
  n_ = n;
  lu_.assign(static_cast<size_t>(n) * n, 0.0);
  row_swap_.resize(n);
  col_swap_.resize(n);
  double* lu = lu_.data();
  int* rs = row_swap_.data();
  int* cs = col_swap_.data();
  switch (n) {
    case 2: return factorize_n<2>(a, n, lu, rs, cs);
    case 5: return factorize_n<5>(a, n, lu, rs, cs);
    case 8: return factorize_n<8>(a, n, lu, rs, cs);
    case 11: return factorize_n<11>(a, n, lu, rs, cs);
    default: return factorize_n<0>(a, n, lu, rs, cs);
  }
}

void DenseLU::solve(Eigen::VectorXd& b) const {
  const int n = n_;
  const double* lu = lu_.data();
  const int* rs = row_swap_.data();
  const int* cs = col_swap_.data();
  double* x = b.data();
  switch (n) {
    case 2: return solve_n<2>(n, lu, rs, cs, x);
    case 5: return solve_n<5>(n, lu, rs, cs, x);
    case 8: return solve_n<8>(n, lu, rs, cs, x);
    case 11: return solve_n<11>(n, lu, rs, cs, x);
    default: return solve_n<0>(n, lu, rs, cs, x);
  }
}

}  // namespace ttsep::detail
