// Direct solver for the block-tridiagonal system of the non-hydrostatic
// pressure in a flume: one K x K block row per cell (the K pressures on the
// layer interfaces below the surface), coupled only to the two neighbouring
// cells. Block Thomas algorithm (block LU without pivoting between blocks,
// partial pivoting inside each diagonal block): O(N K^3) per solve, no
// iterations.
//
// Blocks are stored column by column, so that a column of a block is one
// contiguous vector of its K rows. Each diagonal block is eliminated by
// Gauss-Jordan on columns: per pivot, the multipliers of all rows form one
// vector and every column is updated by one vector operation, with no row
// ever moved (the pivot rows are remembered and the solution read from them
// at the end). Up to 8 layers on a processor with AVX-512 a column is one
// register and the whole elimination of [D | U | r] (2K + 1 columns) runs in
// registers; otherwise the same algorithm runs on columns in memory.
//
// The layer count is a template parameter so that the common cases (1..8
// layers) run fixed-size loops the compiler unrolls and vectorises; Layers = 0
// serves any K at run time.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <utility>
#include <vector>

#ifdef __AVX512F__
#include <immintrin.h>
#endif

namespace hycoast::propagator {

// y <- y - a x over n values (n fixed at compile time when N > 0): the one
// kernel of the elimination, on columns that never overlap.
template <int N>
inline void subtract_scaled(double* __restrict y, const double* __restrict x, double a, int n) {
  const int count = N > 0 ? N : n;
  for (int c = 0; c < count; ++c) y[c] -= a * x[c];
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
    pivot_row_.assign(layers, 0);
    used_.assign(layers, 0);
    multiplier_.assign(layers, 0.0);
    inverse_pivot_.assign(layers, 0.0);
    reordered_.assign(layers, 0.0);
  }
  int cells() const { return static_cast<int>(active_.size()); }

  // Row i: lower(i) x_{i-1} + diagonal(i) x_i + upper(i) x_{i+1} = rhs(i);
  // block entry (r, c) at [c * K + r] (column by column).
  double* lower(int i) { return &lower_[i * block_size()]; }
  double* diagonal(int i) { return &diagonal_[i * block_size()]; }
  double* upper(int i) { return &upper_[i * block_size()]; }
  double* rhs(int i) { return &rhs_[static_cast<std::size_t>(i) * k()]; }
  static int entry(int row, int column, int layers) { return column * layers + row; }
  // An inactive row is x_i = 0 (dry or breaking cell: no non-hydrostatic
  // pressure); its blocks are ignored and the neighbours' couplings to it vanish.
  void set_active(int i, bool active) { active_[i] = active ? 1 : 0; }
  bool active(int i) const { return active_[i] != 0; }

  // Solves in place: on return rhs(i) holds x_i. Blocks are overwritten:
  // upper(i) by X_i = D'_i^-1 U_i, rhs(i) first by y_i = D'_i^-1 (r_i - L_i y_{i-1}),
  // with D'_i = D_i - L_i X_{i-1}; then x_i = y_i - X_i x_{i+1} backwards.
  void solve() {
    const int n = cells(), K = k();
    bool previous_active = false;
    for (int i = 0; i < n; ++i) {
      if (!active_[i]) {
        std::fill(rhs(i), rhs(i) + K, 0.0);
        previous_active = false;
        continue;
      }
      const bool next_active = i + 1 < n && active_[i + 1];
      const double* coupling = previous_active ? lower(i) : nullptr;
      const double* previous_x = previous_active ? upper(i - 1) : nullptr;
      const double* previous_y = previous_active ? rhs(i - 1) : nullptr;
      double* outgoing = next_active ? upper(i) : nullptr;
#ifdef __AVX512F__
      if constexpr (Layers > 0 && Layers <= 8) {
        eliminate_in_registers(diagonal(i), rhs(i), coupling, previous_x, previous_y, outgoing);
        previous_active = true;
        continue;
      }
#endif
      eliminate(diagonal(i), rhs(i), coupling, previous_x, previous_y, outgoing);
      previous_active = true;
    }
    for (int i = n - 2; i >= 0; --i) {
      if (!active_[i] || !active_[i + 1]) continue;
      // y_i <- y_i - X_i x_{i+1}, column by column of X_i.
      const double* x = upper(i);
      const double* next = rhs(i + 1);
      double* y = rhs(i);
      for (int c = 0; c < K; ++c) subtract_scaled<Layers>(y, x + c * K, next[c], K);
    }
  }

 private:
  int k() const { return Layers > 0 ? Layers : layers_; }
  std::size_t block_size() const { return static_cast<std::size_t>(k()) * k(); }

  // The Schur complement and the elimination of one block row, on columns in
  // memory (any K): d <- D - L X_{i-1} and y <- r - L y_{i-1} (when coupled),
  // then Gauss-Jordan with partial pivoting on the columns of [d | outgoing | y].
  // Pivot step `col`: p = the not yet used row with the largest |d(p, col)|;
  // multipliers m_r = d(r, col) / d(p, col) for r != p (m_p = 0); every later
  // column c of d, every column of outgoing and y lose m * (their entry in
  // row p). Row p is the pivot of column col: once all columns are done,
  // unknown col is row p of [outgoing | y] divided by d(p, col).
  void eliminate(double* d, double* y, const double* coupling, const double* previous_x,
                 const double* previous_y, double* outgoing) {
    const int K = k();
    if (coupling) {
      // column c of D' -= sum over m of (column m of L) X_{i-1}(m, c), over
      // the rows where column m of L is not zero (the layer couplings are
      // banded: a few rows about m, and the bed's columns 0 and 1).
      for (int m = 0; m < K; ++m) {
        const double* l = coupling + m * K;
        int first = 0, last = K - 1;
        while (first <= last && l[first] == 0.0) ++first;
        while (last >= first && l[last] == 0.0) --last;
        const int rows = last - first + 1;
        if (rows <= 0) continue;
        for (int c = 0; c < K; ++c) subtract_scaled<0>(d + c * K + first, l + first, previous_x[c * K + m], rows);
        subtract_scaled<0>(y + first, l + first, previous_y[m], rows);
      }
    }
    double* multiplier = multiplier_.data();
    char* used = used_.data();
    std::fill(used_.begin(), used_.end(), 0);
    for (int col = 0; col < K; ++col) {
      const double* column = d + col * K;
      int p = -1;
      for (int r = 0; r < K; ++r) {
        if (!used[r] && (p < 0 || std::abs(column[r]) > std::abs(column[p]))) p = r;
      }
      used[p] = 1;
      pivot_row_[col] = p;
      const double inverse = 1.0 / column[p];
      inverse_pivot_[p] = inverse;
      for (int r = 0; r < K; ++r) multiplier[r] = r == p ? 0.0 : column[r] * inverse;
      for (int c = col + 1; c < K; ++c) subtract_scaled<Layers>(d + c * K, multiplier, d[c * K + p], K);
      if (outgoing) {
        for (int c = 0; c < K; ++c) subtract_scaled<Layers>(outgoing + c * K, multiplier, outgoing[c * K + p], K);
      }
      subtract_scaled<Layers>(y, multiplier, y[p], K);
    }
    auto read_out = [&](double* column) {
      for (int j = 0; j < K; ++j) reordered_[j] = column[pivot_row_[j]] * inverse_pivot_[pivot_row_[j]];
      std::copy(reordered_.begin(), reordered_.begin() + K, column);
    };
    if (outgoing) {
      for (int c = 0; c < K; ++c) read_out(outgoing + c * K);
    }
    read_out(y);
  }

#ifdef __AVX512F__
  // Lane `index[j]` of v into lane j. (The masked forms of the intrinsics
  // here and below, all lanes on: GCC 12 warns on the undefined pass-through
  // of the unmasked ones.)
  static __m512d permute_lanes(__m512i index, __m512d v) { return _mm512_mask_permutexvar_pd(v, 0xFF, index, v); }
  // The largest of the 8 lanes, in every lane.
  static __m512d broadcast_max(__m512d v) {
    v = _mm512_mask_max_pd(v, 0xFF, v, _mm512_mask_shuffle_f64x2(v, 0xFF, v, v, _MM_SHUFFLE(1, 0, 3, 2)));
    v = _mm512_mask_max_pd(v, 0xFF, v, _mm512_mask_shuffle_f64x2(v, 0xFF, v, v, _MM_SHUFFLE(2, 3, 0, 1)));
    return _mm512_mask_max_pd(v, 0xFF, v, _mm512_mask_permute_pd(v, 0xFF, v, 0x55));
  }

  // The same Schur complement and elimination for K <= 8 with each column of
  // D', X and y in one AVX-512 register (row r in lane r, lanes K..7 zero and
  // never pivots): the 2K + 1 columns never leave the registers, and the
  // pivot bookkeeping is lane masks.
  static void eliminate_in_registers(const double* d_in, double* y_io, const double* coupling,
                                     const double* previous_x, const double* previous_y, double* outgoing) {
    constexpr int K = Layers;
    constexpr __mmask8 rows = static_cast<__mmask8>((1u << K) - 1u);
    __m512d d[K], x[K];
    __m512d y = _mm512_maskz_loadu_pd(rows, y_io);
    for (int c = 0; c < K; ++c) d[c] = _mm512_maskz_loadu_pd(rows, d_in + c * K);
    if (coupling) {
      __m512d l[K];
      for (int m = 0; m < K; ++m) l[m] = _mm512_maskz_loadu_pd(rows, coupling + m * K);
      for (int c = 0; c < K; ++c) {
        for (int m = 0; m < K; ++m) d[c] = _mm512_fnmadd_pd(l[m], _mm512_set1_pd(previous_x[c * K + m]), d[c]);
      }
      for (int m = 0; m < K; ++m) y = _mm512_fnmadd_pd(l[m], _mm512_set1_pd(previous_y[m]), y);
    }
    for (int c = 0; c < K; ++c) x[c] = outgoing ? _mm512_maskz_loadu_pd(rows, outgoing + c * K) : _mm512_setzero_pd();
    __mmask8 unused = rows;
    __m512i pivot_rows = _mm512_setzero_si512();  // lane j: the pivot row of column j
    __m512d inverse_pivots = _mm512_setzero_pd();  // lane p: 1 / pivot of row p
    for (int col = 0; col < K; ++col) {
      // The unused row with the largest |d(r, col)| (the lowest row on a tie);
      // the last column has one row left.
      __mmask8 at = unused;
      if (col + 1 < K) {
        const __m512d size = _mm512_mask_mov_pd(_mm512_set1_pd(-1.0), unused, _mm512_abs_pd(d[col]));
        at = _mm512_mask_cmp_pd_mask(unused, size, broadcast_max(size), _CMP_EQ_OQ);
        if (at == 0) at = unused;  // NaN in the column: any row; the result is NaN
      }
      const int p = __builtin_ctz(at);
      const __mmask8 row_p = static_cast<__mmask8>(1u << p);
      unused = static_cast<__mmask8>(unused & ~row_p);
      const __m512i lane_p = _mm512_set1_epi64(p);
      const __m512d inverse = _mm512_div_pd(_mm512_set1_pd(1.0), permute_lanes(lane_p, d[col]));
      pivot_rows = _mm512_mask_mov_epi64(pivot_rows, static_cast<__mmask8>(1u << col), lane_p);
      inverse_pivots = _mm512_mask_mov_pd(inverse_pivots, row_p, inverse);
      const __m512d multiplier = _mm512_maskz_mul_pd(static_cast<__mmask8>(~row_p), d[col], inverse);
      for (int c = col + 1; c < K; ++c) {
        d[c] = _mm512_fnmadd_pd(multiplier, permute_lanes(lane_p, d[c]), d[c]);
      }
      if (outgoing) {
        for (int c = 0; c < K; ++c) x[c] = _mm512_fnmadd_pd(multiplier, permute_lanes(lane_p, x[c]), x[c]);
      }
      y = _mm512_fnmadd_pd(multiplier, permute_lanes(lane_p, y), y);
    }
    // Unknown j = row pivot_rows[j] over its pivot.
    auto read_out = [&](__m512d column) { return permute_lanes(pivot_rows, _mm512_mul_pd(column, inverse_pivots)); };
    if (outgoing) {
      for (int c = 0; c < K; ++c) _mm512_mask_storeu_pd(outgoing + c * K, rows, read_out(x[c]));
    }
    _mm512_mask_storeu_pd(y_io, rows, read_out(y));
  }
#endif

  int layers_ = 0;
  std::vector<double> lower_, diagonal_, upper_, rhs_;
  std::vector<char> active_;
  std::vector<int> pivot_row_;        // [column] the row that pivoted it
  std::vector<char> used_;            // [row] already a pivot
  std::vector<double> multiplier_;    // [row] of the current pivot step
  std::vector<double> inverse_pivot_; // [row] 1 / its pivot
  std::vector<double> reordered_;     // [unknown] one column read out
};

}  // namespace hycoast::propagator
