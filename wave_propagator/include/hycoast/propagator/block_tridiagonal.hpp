// Direct solver for the block-tridiagonal system of the non-hydrostatic
// pressure in a flume: one K x K block row per cell (the K pressures on the
// layer interfaces below the surface), coupled only to the two neighbouring
// cells. Block Thomas algorithm (block LU without pivoting between blocks,
// partial pivoting inside each diagonal block): O(N K^3) per solve, no
// iterations. Each diagonal block is eliminated by Gauss-Jordan on [D | U | r]
// (fixed K) or by LU and substitutions (any K at run time).
//
// The layer count is a template parameter so that the common cases (1..8
// layers) run fixed-size loops the compiler unrolls and vectorises; Layers = 0
// serves any K at run time. Blocks are row-major; the couplings are sparse
// (a layer's continuity involves its own and the adjacent interfaces), and the
// products skip their zeros.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstring>
#include <utility>
#include <vector>

namespace hycoast::propagator {

// y <- y - a x over n values (n fixed at compile time when N > 0): the one
// kernel of the elimination, on rows that never overlap. Fixed lengths that
// are multiples of 4 use explicit 4-wide vectors (GCC/Clang vector extension).
template <int N>
inline void subtract_scaled(double* y, const double* x, double a, int n) {
  if constexpr (N > 0 && N % 4 == 0) {
    using Vector4 = double __attribute__((vector_size(32)));
    for (int c = 0; c < N; c += 4) {
      Vector4 yv, xv;
      std::memcpy(&yv, y + c, sizeof yv);
      std::memcpy(&xv, x + c, sizeof xv);
      yv -= a * xv;
      std::memcpy(y + c, &yv, sizeof yv);
    }
  } else if constexpr (N > 0) {
    for (int c = 0; c < N; ++c) y[c] -= a * x[c];
  } else {
    for (int c = 0; c < n; ++c) y[c] -= a * x[c];
  }
}

template <int Layers>
class BlockTridiagonal {
 public:
  void resize(int cells, int layers) {
    layers_ = layers;
    const std::size_t block = static_cast<std::size_t>(layers) * layers;
    lower_.assign(cells * block, 0.0);
    diagonal_.assign(cells * block, 0.0);
    upper_.assign(cells * block, 0.0);
    rhs_.assign(static_cast<std::size_t>(cells) * layers, 0.0);
    active_.assign(cells, 0);
    pivot_.assign(layers, 0);
    multiplier_.assign(static_cast<std::size_t>(layers) * layers, 0.0);
  }
  int cells() const { return static_cast<int>(active_.size()); }

  // Row i: lower(i) x_{i-1} + diagonal(i) x_i + upper(i) x_{i+1} = rhs(i);
  // block entry (r, c) at [r * K + c].
  double* lower(int i) { return &lower_[i * block_size()]; }
  double* diagonal(int i) { return &diagonal_[i * block_size()]; }
  double* upper(int i) { return &upper_[i * block_size()]; }
  double* rhs(int i) { return &rhs_[static_cast<std::size_t>(i) * k()]; }
  // An inactive row is x_i = 0 (dry or breaking cell: no non-hydrostatic
  // pressure); its blocks are ignored and the neighbours' couplings to it vanish.
  void set_active(int i, bool active) { active_[i] = active ? 1 : 0; }
  bool active(int i) const { return active_[i] != 0; }

  // Solves in place: on return rhs(i) holds x_i. Blocks are overwritten.
  void solve() {
    const int n = cells(), K = k();
    bool previous_active = false;
    for (int i = 0; i < n; ++i) {
      if (!active_[i]) {
        for (int r = 0; r < K; ++r) rhs(i)[r] = 0.0;
        previous_active = false;
        continue;
      }
      double* d = diagonal(i);
      double* y = rhs(i);
      if (previous_active) {
        // D_i <- D_i - L_i X_{i-1}, r_i <- r_i - L_i y_{i-1}  (X = D'^-1 U, y = D'^-1 r)
        const double* l = lower(i);
        const double* x = upper(i - 1);
        const double* y_previous = rhs(i - 1);
        for (int r = 0; r < K; ++r) {
          for (int m = 0; m < K; ++m) {
            const double factor = l[r * K + m];
            if (factor == 0.0) continue;
            subtract_scaled<Layers>(d + r * K, x + m * K, factor, K);
            y[r] -= factor * y_previous[m];
          }
        }
      }
      if constexpr (Layers > 0) {
        gauss_jordan(d, upper(i), y, i + 1 < n && active_[i + 1]);
      } else {
        factor_in_place(d);
        solve_columns<1>(d, y, 1);
        if (i + 1 < n && active_[i + 1]) solve_columns<Layers>(d, upper(i), K);
      }
      previous_active = true;
    }
    for (int i = n - 2; i >= 0; --i) {
      if (!active_[i] || !active_[i + 1]) continue;
      const double* x = upper(i);
      const double* next = rhs(i + 1);
      double* y = rhs(i);
      for (int r = 0; r < K; ++r) {
        double sum = 0.0;
        for (int c = 0; c < K; ++c) sum += x[r * K + c] * next[c];
        y[r] -= sum;
      }
    }
  }

 private:
  int k() const { return Layers > 0 ? Layers : layers_; }
  std::size_t block_size() const { return static_cast<std::size_t>(k()) * k(); }

  // Gauss-Jordan elimination with partial pivoting of the augmented rows
  // [D | U | r] (fixed K): leaves [I | D^-1 U | D^-1 r]. Every row update of a
  // pivot step is independent of the others, so the arithmetic pipelines,
  // unlike the chained substitutions of LU solves with K right-hand sides.
  void gauss_jordan(const double* d, double* u, double* r, bool with_upper) {
    constexpr int K = Layers > 0 ? Layers : 1;
    constexpr int W = ((2 * K + 1) + 3) / 4 * 4;  // row width, padded to whole vectors
    alignas(32) double aug[K][W];
    for (int row = 0; row < K; ++row) {
      for (int c = 0; c < K; ++c) aug[row][c] = d[row * K + c];
      for (int c = 0; c < K; ++c) aug[row][K + c] = with_upper ? u[row * K + c] : 0.0;
      aug[row][2 * K] = r[row];
      for (int c = 2 * K + 1; c < W; ++c) aug[row][c] = 0.0;
    }
    for (int col = 0; col < K; ++col) {
      int best = col;
      for (int row = col + 1; row < K; ++row) {
        if (std::abs(aug[row][col]) > std::abs(aug[best][col])) best = row;
      }
      if (best != col) {
        for (int c = 0; c < W; ++c) std::swap(aug[col][c], aug[best][c]);
      }
      const double inverse = 1.0 / aug[col][col];
      for (int c = 0; c < W; ++c) aug[col][c] *= inverse;
      for (int row = 0; row < K; ++row) {
        if (row == col) continue;
        const double factor = aug[row][col];
        if (factor != 0.0) subtract_scaled<W>(aug[row], aug[col], factor, W);
      }
    }
    for (int row = 0; row < K; ++row) {
      if (with_upper) {
        for (int c = 0; c < K; ++c) u[row * K + c] = aug[row][K + c];
      }
      r[row] = aug[row][2 * K];
    }
  }

  // LU with partial pivoting of the K x K block a (Doolittle, in place; the
  // row exchanges are kept in pivot_ and applied to the right-hand sides). The
  // multipliers are kept aside while eliminating, so every row update runs over
  // the full, fixed-length row (the pivot row is already zero left of its pivot).
  void factor_in_place(double* a) {
    const int K = k();
    double* multiplier = multiplier_.data();
    for (int col = 0; col < K; ++col) {
      int best = col;
      for (int r = col + 1; r < K; ++r) {
        if (std::abs(a[r * K + col]) > std::abs(a[best * K + col])) best = r;
      }
      pivot_[col] = best;
      if (best != col) {
        for (int c = 0; c < K; ++c) {
          std::swap(a[col * K + c], a[best * K + c]);
          std::swap(multiplier[col * K + c], multiplier[best * K + c]);
        }
      }
      const double inverse = 1.0 / a[col * K + col];
      for (int r = col + 1; r < K; ++r) {
        const double factor = a[r * K + col] * inverse;
        multiplier[r * K + col] = factor;
        if (factor != 0.0) subtract_scaled<Layers>(a + r * K, a + col * K, factor, K);
      }
    }
    for (int r = 1; r < K; ++r) {
      for (int c = 0; c < r; ++c) a[r * K + c] = multiplier[r * K + c];
    }
  }
  // b (K rows of `columns` values, row-major) <- A^-1 b with the factors of A
  // (Columns > 0: that many, fixed at compile time).
  template <int Columns>
  void solve_columns(const double* a, double* b, int columns) const {
    const int K = k();
    for (int r = 0; r < K; ++r) {
      if (pivot_[r] != r) {
        for (int c = 0; c < columns; ++c) std::swap(b[r * columns + c], b[pivot_[r] * columns + c]);
      }
    }
    for (int r = 1; r < K; ++r) {
      for (int m = 0; m < r; ++m) {
        const double factor = a[r * K + m];
        if (factor != 0.0) subtract_scaled<Columns>(b + r * columns, b + m * columns, factor, columns);
      }
    }
    for (int r = K - 1; r >= 0; --r) {
      for (int m = r + 1; m < K; ++m) {
        const double factor = a[r * K + m];
        if (factor != 0.0) subtract_scaled<Columns>(b + r * columns, b + m * columns, factor, columns);
      }
      const double inverse = 1.0 / a[r * K + r];
      for (int c = 0; c < columns; ++c) b[r * columns + c] *= inverse;
    }
  }

  int layers_ = 0;
  std::vector<double> lower_, diagonal_, upper_, rhs_;
  std::vector<char> active_;
  std::vector<int> pivot_;
  std::vector<double> multiplier_;
};

}  // namespace hycoast::propagator
