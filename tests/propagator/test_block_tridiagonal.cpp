// The direct block-tridiagonal solver of the non-hydrostatic pressure
// (BlockTridiagonal<K>) against a dense LU solve (Eigen) of the same system:
// random blocks that need row exchanges (small diagonals), couplings with
// zeros (as the layer couplings have), inactive rows (dry or breaking cells:
// x = 0 there and no coupling through them), for the fixed layer counts and
// for the run-time one.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

#include "hycoast/propagator/block_tridiagonal.hpp"

namespace hp = hycoast::propagator;

namespace {

struct System {
  int cells = 0, layers = 0;
  std::vector<double> lower, diagonal, upper, rhs;  // blocks, entry (r, c) at [r * K + c]
  std::vector<char> active;
};

// Blocks of order one with a few exact zeros in the couplings and a diagonal
// block whose largest entries lie off the diagonal, so that partial pivoting
// must exchange rows; every fifth cell (and the first) inactive.
System random_system(int cells, int layers, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  System s;
  s.cells = cells;
  s.layers = layers;
  const int block = layers * layers;
  s.lower.resize(cells * block);
  s.diagonal.resize(cells * block);
  s.upper.resize(cells * block);
  s.rhs.resize(cells * layers);
  s.active.resize(cells);
  for (int i = 0; i < cells; ++i) {
    s.active[i] = (i % 5 == 0) ? 0 : 1;
    for (int r = 0; r < layers; ++r) {
      s.rhs[i * layers + r] = value(random);
      for (int c = 0; c < layers; ++c) {
        const int e = i * block + r * layers + c;
        s.lower[e] = (r + c) % 3 == 0 ? 0.0 : 0.3 * value(random);
        s.upper[e] = (r * c) % 4 == 1 ? 0.0 : 0.3 * value(random);
        // A dominant entry one column to the right of the diagonal (cyclic).
        s.diagonal[e] = (c == (r + 1) % layers ? 4.0 : 0.0) + (r == c ? 0.01 : 0.5) * value(random);
      }
    }
  }
  return s;
}

template <int Layers>
std::vector<double> solve_blocks(const System& s) {
  hp::BlockTridiagonal<Layers> m;
  m.resize(s.cells, s.layers);
  const int block = s.layers * s.layers;
  for (int i = 0; i < s.cells; ++i) {
    m.set_active(i, s.active[i] != 0);
    for (int r = 0; r < s.layers; ++r) {
      for (int c = 0; c < s.layers; ++c) {
        const int from = i * block + r * s.layers + c, to = hp::BlockTridiagonal<Layers>::entry(r, c, s.layers);
        m.lower(i)[to] = s.lower[from];
        m.diagonal(i)[to] = s.diagonal[from];
        m.upper(i)[to] = s.upper[from];
      }
    }
    std::copy_n(&s.rhs[i * s.layers], s.layers, m.rhs(i));
  }
  m.solve();
  std::vector<double> x(s.cells * s.layers);
  for (int i = 0; i < s.cells; ++i) std::copy_n(m.rhs(i), s.layers, &x[i * s.layers]);
  return x;
}

// The same system as one dense matrix over the active rows (an inactive cell's
// unknowns are zero, so its columns drop out), solved by LU with partial pivoting.
std::vector<double> solve_dense(const System& s) {
  const int K = s.layers, n = s.cells * K;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < s.cells; ++i) {
    for (int r = 0; r < K; ++r) {
      const int row = i * K + r;
      if (!s.active[i]) {
        a(row, row) = 1.0;
        continue;
      }
      b(row) = s.rhs[row];
      for (int c = 0; c < K; ++c) {
        const int e = i * K * K + r * K + c;
        a(row, i * K + c) = s.diagonal[e];
        if (i > 0 && s.active[i - 1]) a(row, (i - 1) * K + c) = s.lower[e];
        if (i + 1 < s.cells && s.active[i + 1]) a(row, (i + 1) * K + c) = s.upper[e];
      }
    }
  }
  const Eigen::VectorXd x = a.partialPivLu().solve(b);
  return std::vector<double>(x.data(), x.data() + n);
}

template <int Layers>
void expect_dense_solution(int layers) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const System s = random_system(23, layers, seed);
    const std::vector<double> x = solve_blocks<Layers>(s), reference = solve_dense(s);
    double scale = 0.0;
    for (double v : reference) scale = std::max(scale, std::abs(v));
    ASSERT_GT(scale, 0.1);
    for (std::size_t e = 0; e < x.size(); ++e) {
      const int cell = static_cast<int>(e) / layers;
      if (!s.active[cell]) {
        EXPECT_EQ(x[e], 0.0) << "inactive cell " << cell;
      } else {
        EXPECT_NEAR(x[e], reference[e], 1e-11 * scale) << "layers " << layers << " seed " << seed << " entry " << e;
      }
    }
  }
}

}  // namespace

TEST(BlockTridiagonal, FixedLayerCountsMatchDenseLu) {
  expect_dense_solution<1>(1);
  expect_dense_solution<2>(2);
  expect_dense_solution<3>(3);
  expect_dense_solution<4>(4);
  expect_dense_solution<5>(5);
  expect_dense_solution<8>(8);
}

TEST(BlockTridiagonal, RunTimeLayerCountMatchesDenseLu) {
  expect_dense_solution<0>(3);
  expect_dense_solution<0>(8);
  expect_dense_solution<0>(12);
}
