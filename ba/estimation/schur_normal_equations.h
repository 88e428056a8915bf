// The Gauss-Newton normal equations of a ceres::Problem whose points (the eliminated
// blocks; each residual touches at most one) are eliminated by the Schur complement,
// with the reduced system formed by batched matrix products instead of Ceres' cell by
// cell updates (docs/performance.md: those run 12x below the machine's product rate).
//
// Linearize() evaluates every residual block through its CostFunction (loss corrected as
// Ceres does, Triggs et al. 1999; Jacobians moved to tangent space by each block's
// manifold: tangent_residual.h, shared with the covariance's Jacobian) and keeps, per
// point k: its information W_k, its gradient g_k and its coupling C_k = F^T E to the
// reduced columns it touches; and the reduced information U and gradient g_f. Solve()
// then forms, for a Levenberg-Marquardt diagonal D,
//   S = U + D_f - sum_k C_k (W_k + D_k)^-1 C_k^T
// a batch of points at a time (points that touch the same reduced columns stacked into
// one m x 3B matrix G, one symmetric rank-3B product per batch), factorises S by
// Cholesky and back-substitutes each point. Everything is in the column-scaled space of
// the Jacobian (scale 1 / (1 + |J column|), as Ceres' jacobian_scaling).
// U and S are held by parts (partitioned_reduced_system.h): in a multi-pass campaign
// one part a pass plus the columns every pass shares, so the memory and the
// factorisation grow with the passes, not with their square and cube; with every point
// in every image, one dense part, the whole S.
//
// Every sum runs in a fixed order (points in the caller's order, cut into two fixed
// pieces whose sums are added in order; residuals in the problem's order), so a solve
// gives the same bits in every run, on one thread or two.
#ifndef BORESIGHT_BA_ESTIMATION_SCHUR_NORMAL_EQUATIONS_H_
#define BORESIGHT_BA_ESTIMATION_SCHUR_NORMAL_EQUATIONS_H_

#include <ceres/problem.h>

#include <Eigen/Core>
#include <climits>
#include <cstdint>
#include <string>
#include <vector>

#include "ba/estimation/fixed_pieces.h"
#include "ba/estimation/partitioned_reduced_system.h"
#include "ba/estimation/tangent_residual.h"

namespace boresight {

class SchurNormalEquations {
 public:
  // The structure of `problem` with `eliminated` (free blocks of at most 6 tangent
  // parameters) eliminated. False with *why when the problem does not have it: a residual
  // touching two eliminated blocks, a block with bounds, an eliminated block that is not
  // a free block of the problem, a part of the reduced system (own and shared columns)
  // over max_part_columns.
  bool Init(ceres::Problem* problem, const std::vector<double*>& eliminated,
            std::string* why, int max_part_columns = INT_MAX);
  // Threads for Linearize, Cost and the forming of S in Solve: 1 or 2 (more are taken
  // as 2). The work is cut into the same fixed pieces, summed in the same order,
  // whatever the count, so the bits do not depend on it.
  void set_threads(int threads) { threads_ = threads > 1 ? 2 : 1; }

  int reduced_columns() const { return nf_; }
  // The parts U and S are held in, the columns they share, the largest part's columns.
  int reduced_parts() const { return u_.partition().parts(); }
  int shared_columns() const { return u_.partition().shared; }
  int largest_part_columns() const { return u_.LargestPart(); }
  // Residual rows of the problem (the terms of the cost).
  int64_t residual_rows() const { return residual_rows_; }
  // Tangent columns of all free blocks: the reduced ones, then the points'.
  int columns() const { return nf_ + ne_; }

  // 1/2 sum of rho(|r|^2) at the blocks' current values (may be infinite or NaN: a robust
  // scale beyond double range); false when a residual cannot be evaluated there (its
  // cost function fails, or a residual is not finite).
  bool Cost(double* cost);
  // Residuals and Jacobians at the current values: the normal equations' pieces, the
  // cost (as Cost), the gradient. The column scale is fixed at the first call. False
  // when a residual or a Jacobian cannot be evaluated.
  bool Linearize(double* cost);

  // diag(J_s^T J_s), J_s the scaled Jacobian (reduced columns, then points').
  const Eigen::VectorXd& ScaledDiagonal() const { return diagonal_; }
  // J^T r (unscaled tangent space), for the gradient test.
  const Eigen::VectorXd& Gradient() const { return gradient_; }
  const Eigen::VectorXd& Scale() const { return scale_; }

  // Solves (J_s^T J_s + diag(d)) y = -J_s^T r for the scaled step y (reduced columns,
  // then points'); the tangent step is Scale() .* y. False when S or a point's
  // (W_k + D_k) is not positive definite.
  bool Solve(const Eigen::VectorXd& d, Eigen::VectorXd* y);
  // -(g_s^T y + 1/2 y^T J_s^T J_s y): the decrease the linear model predicts.
  double ModelCostChange(const Eigen::VectorXd& y) const;

  // The free blocks' values (ambient), in a fixed order; Restore writes them back.
  void Save(std::vector<double>* x) const;
  void Restore(const std::vector<double>& x);
  // Writes x [+] delta (tangent step, Scale() .* y) into the blocks; x as Save gave it.
  bool Plus(const std::vector<double>& x, const Eigen::VectorXd& delta);

 private:
  static constexpr int kPoint = -2;  // Param::block of the residual's point
  // The pieces Linearize, Cost and Solve cut the points into (fixed_pieces.h; the last
  // also takes the residuals without a point).
  static constexpr int kPieces = kFixedPieces;

  struct Block {
    double* values = nullptr;
    int ambient = 0, tangent = 0;
    int column = 0;  // first tangent column (reduced: in S; points: after nf_)
    const ceres::Manifold* manifold = nullptr;
    // Reduced blocks: the part (-1: shared) and the first row in the part's matrix (a
    // shared block: among the shared rows; Row() gives it in a part).
    int part = 0, row = 0;
  };
  struct Param {
    double* values = nullptr;  // as the cost function takes it
    int block = -1;            // reduced block index, kPoint, or -1 (constant)
    int local = 0;             // first row in the point's C_k (reduced blocks only)
  };
  struct Residual {  // params_[first .. first + count)
    const ceres::CostFunction* cost = nullptr;
    const ceres::LossFunction* loss = nullptr;
    uint32_t first = 0, count = 0;
  };
  struct Point {
    Block block;
    std::vector<int> residuals;
    int group = 0;
    size_t c_offset = 0;  // C_k at c_[c_offset], m x e column-major (m: group columns)
    size_t w_offset = 0;  // W_k and its factor at w_[w_offset], l_[w_offset], e x e
  };
  // Points that touch the same reduced blocks share one batched product.
  struct Group {
    std::vector<int> blocks;   // reduced blocks, ascending row in the part
    std::vector<int> columns;  // their reduced columns, in that order
    std::vector<int> rows;     // the columns' rows in the part's matrix, ascending
    int part = 0;
    std::vector<int> points;
  };
  // One piece's work space: one residual's values and Jacobians, and the piece's share
  // of the reduced information, gradient and cost. Each on its own cache lines: its cost
  // is written per residual, and a line shared by the two threads' workspaces would be
  // passed between the cores at every write (the second thread then gave no gain).
  struct alignas(64) Workspace {
    TangentResidual eval;                  // the residual, its tangent Jacobians
    std::vector<TangentParameter> params;  // the residual's blocks, for eval
    PartitionedReducedSystem u;  // lower triangles
    Eigen::VectorXd g_f;         // nf
    double cost = 0.0;
    double sum = 0.0;  // the piece's cost so far
    bool ok = true;
  };

  // A reduced block's first row in part `part`'s matrix.
  int Row(const Block& b, int part) const {
    return b.part >= 0 ? b.row : u_.partition().part_size[part] + b.row;
  }
  // Residual r (of point `point`, or -1) into ws->eval (tangent_residual.h): its values,
  // cost and (on request) tangent Jacobians, loss corrected.
  bool EvaluateResidual(const Residual& r, int point, bool jacobians,
                        Workspace* ws) const;
  void AccumulateResidual(const Residual& r, int point, Workspace* ws);
  // The residuals of piece `piece`: its points', then (last piece) the free ones.
  template <typename F>
  bool ForEachResidualOf(int piece, F f) const;

  int threads_ = 1;
  std::vector<Block> reduced_;
  std::vector<Point> points_;
  std::vector<Residual> residuals_;
  std::vector<Param> params_;
  std::vector<int> free_residuals_;  // touching no point
  std::vector<Group> groups_;
  int nf_ = 0, ne_ = 0;
  int64_t residual_rows_ = 0;
  bool scaled_ = false;

  // Normal equations at the last linearization (unscaled tangent space).
  PartitionedReducedSystem u_;       // lower triangles
  Eigen::VectorXd g_f_;              // nf
  std::vector<double> w_, g_e_, c_;  // per point: e x e, e, m x e
  Eigen::VectorXd gradient_, diagonal_, scale_;
  std::vector<RowMajorMatrix> plus_jacobian_;  // per reduced block with a manifold
  Workspace pieces_[kPieces];
  // Work space of Solve: S, the other piece's share of it, and each piece's batch.
  struct alignas(64) SolveSpace {  // (own cache lines, as Workspace)
    Eigen::MatrixXd batch, partial;
    Eigen::VectorXd h_batch, bg, sg;
    Eigen::VectorXd b;  // the piece's share of the reduced right-hand side
    bool ok = true;
  };
  PartitionedReducedSystem s_, s_other_;
  SolveSpace solve_pieces_[kPieces];
  std::vector<double> l_;  // per point: Cholesky factor of W_k + D_k
};

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_SCHUR_NORMAL_EQUATIONS_H_
