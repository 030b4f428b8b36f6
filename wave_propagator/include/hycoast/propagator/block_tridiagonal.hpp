// Direct solver for the block-tridiagonal system of the non-hydrostatic
// pressure in a flume: one K x K block row per cell (the K pressures on the
// layer interfaces below the surface), coupled only to the two neighbouring
// cells. Block Thomas algorithm (block LU without inter-block pivoting, partial
// pivoting inside each diagonal block): O(N K^3) per solve, no iterations.
//
// The layer count is a template parameter so that the common cases (1..8
// layers) use fixed-size Eigen blocks on the stack; Eigen::Dynamic serves any K.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace hycoast::propagator {

template <int Layers>
class BlockTridiagonal {
 public:
  using Block = Eigen::Matrix<double, Layers, Layers>;
  using Vector = Eigen::Matrix<double, Layers, 1>;

  void resize(int cells, int layers) {
    layers_ = layers;
    lower_.assign(cells, Block::Zero(layers, layers));
    diagonal_.assign(cells, Block::Zero(layers, layers));
    upper_.assign(cells, Block::Zero(layers, layers));
    rhs_.assign(cells, Vector::Zero(layers));
    active_.assign(cells, 0);
  }
  int cells() const { return static_cast<int>(diagonal_.size()); }

  // Row i: lower(i) x_{i-1} + diagonal(i) x_i + upper(i) x_{i+1} = rhs(i).
  Block& lower(int i) { return lower_[i]; }
  Block& diagonal(int i) { return diagonal_[i]; }
  Block& upper(int i) { return upper_[i]; }
  Vector& rhs(int i) { return rhs_[i]; }
  // An inactive row is x_i = 0 (dry or breaking cell: no non-hydrostatic
  // pressure); its blocks are ignored and the neighbours' couplings to it vanish.
  void set_active(int i, bool active) { active_[i] = active ? 1 : 0; }
  bool active(int i) const { return active_[i] != 0; }

  // Solves in place: on return rhs(i) holds x_i. The upper blocks are
  // overwritten by diagonal'^-1 upper during the elimination.
  void solve() {
    const int n = cells();
    Eigen::PartialPivLU<Block> lu;
    bool previous_active = false;
    for (int i = 0; i < n; ++i) {
      if (!active_[i]) {
        rhs_[i].setZero();
        previous_active = false;
        continue;
      }
      if (previous_active) {
        // D_i <- D_i - L_i X_{i-1}, r_i <- r_i - L_i y_{i-1}  (X = D'^-1 U, y = D'^-1 r)
        diagonal_[i].noalias() -= lower_[i] * upper_[i - 1];
        rhs_[i].noalias() -= lower_[i] * rhs_[i - 1];
      }
      lu.compute(diagonal_[i]);
      rhs_[i] = lu.solve(rhs_[i]);
      const bool next_active = i + 1 < n && active_[i + 1];
      if (next_active) upper_[i] = lu.solve(upper_[i]);
      previous_active = true;
    }
    for (int i = n - 2; i >= 0; --i) {
      if (active_[i] && active_[i + 1]) rhs_[i].noalias() -= upper_[i] * rhs_[i + 1];
    }
  }

 private:
  int layers_ = 0;
  std::vector<Block, Eigen::aligned_allocator<Block>> lower_, diagonal_, upper_;
  std::vector<Vector, Eigen::aligned_allocator<Vector>> rhs_;
  std::vector<char> active_;
};

}  // namespace hycoast::propagator
