// TridiagonalFactor: the Thomas factorisation of the constant tridiagonal matrix of a string's
// backward-Euler step. Zero-rest-length springs are linear, so the matrix depends only on the
// parameters and the step: it is factored once and each string's solve is two O(n) sweeps.
#pragma once

#include <vector>

#include "scene_spec.hpp"

namespace lahaut::custom {

// n x n matrix with `first` on the diagonal of row 0, `diag` on the rest of the diagonal and
// `off` on both off-diagonals. The string matrices are strictly diagonally dominant
// (diag > 2|off|, first > |off|), so the factorisation needs no pivoting and never divides by ~0.
class TridiagonalFactor {
 public:
  void factor(int n, double first, double diag, double off) {
    n_ = n;
    off_ = off;
    cp_.assign(n, 0.0);
    inv_.assign(n, 0.0);
    if (n == 0) return;
    inv_[0] = 1.0 / first;
    cp_[0] = off * inv_[0];
    for (int i = 1; i < n; ++i) {
      inv_[i] = 1.0 / (diag - off * cp_[i - 1]);
      cp_[i] = off * inv_[i];
    }
  }

  // Solves in place; the three axes share the matrix, so a Vec3 right-hand side is three solves.
  void solve(Vec3* r) const {
    if (n_ == 0) return;
    r[0] *= inv_[0];
    for (int i = 1; i < n_; ++i) r[i] = (r[i] - off_ * r[i - 1]) * inv_[i];
    for (int i = n_ - 2; i >= 0; --i) r[i] -= cp_[i] * r[i + 1];
  }

  // Solves `batch` systems at once, interleaved: unknown i of system b is r[i * batch + b]. The
  // systems are independent, so their recurrences overlap instead of each waiting on itself.
  void solve_batch(Vec3* r, int batch) const {
    if (n_ == 0) return;
    for (int b = 0; b < batch; ++b) r[b] *= inv_[0];
    for (int i = 1; i < n_; ++i) {
      const double inv = inv_[i];
      Vec3* ri = r + static_cast<size_t>(i) * batch;
      const Vec3* rp = ri - batch;
      for (int b = 0; b < batch; ++b) ri[b] = (ri[b] - off_ * rp[b]) * inv;
    }
    for (int i = n_ - 2; i >= 0; --i) {
      const double cp = cp_[i];
      Vec3* ri = r + static_cast<size_t>(i) * batch;
      const Vec3* rn = ri + batch;
      for (int b = 0; b < batch; ++b) ri[b] -= cp * rn[b];
    }
  }

  int size() const { return n_; }

 private:
  int n_ = 0;
  double off_ = 0.0;
  std::vector<double> cp_;   // modified super-diagonal
  std::vector<double> inv_;  // inverse of the modified diagonal
};

}  // namespace lahaut::custom
