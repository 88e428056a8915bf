// Two passes over the Jacobian rows grouped by eliminated block: the first forms the
// reduced information S = C - sum_k B_k W_k^-1 B_k^T, the second each point's marginal
// from S^-1. Nothing is kept per point between the passes (a point's rows are re-read),
// so memory is the Jacobian plus two dense matrices of each part at a time (S's part and
// its factor, then the factor and S^-1 there). Each point works on the compact list of
// the reduced columns its rows touch; when that is every column of its part (every point
// in every image of a pass), its part of S is updated by batched products.
#include "ba/estimation/schur_covariance.h"

#include <ceres/crs_matrix.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "ba/estimation/fixed_pieces.h"
#include "ba/estimation/jacobian_crs.h"
#include "ba/estimation/partitioned_reduced_system.h"

namespace boresight {
namespace {

constexpr int kMaxBlock = 6;
using SmallMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBlock, kMaxBlock>;

std::string Figure(const char* format, double value) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), format, value);
  return buf;
}

// One eliminated block's scaled W_k and B_k (reduced columns `touched`, ascending).
struct PointSystem {
  SmallMatrix w;
  Eigen::MatrixXd b;  // touched x e
  std::vector<int> touched;
  std::vector<int> local;  // Build's scratch: reduced column -> index in `touched`
};

class SchurWorker {
 public:
  SchurWorker(const ceres::CRSMatrix& j, int n_eliminated_columns,
              const std::vector<int>& block_of_column, const std::vector<int>& first_column,
              const std::vector<int>& size, const Eigen::VectorXd& scale)
      : j_(j),
        ne_(n_eliminated_columns),
        block_of_column_(block_of_column),
        first_(first_column),
        size_(size),
        scale_(scale),
        local_(j.num_cols - n_eliminated_columns, -1) {}

  // Rows grouped by the eliminated block they touch (-1: none). False if a row touches
  // two eliminated blocks (*row is then that row).
  bool GroupRows(int* row) {
    const int nb = static_cast<int>(first_.size());
    std::vector<int> block_of_row(j_.num_rows, -1), count(nb + 1, 0);
    for (int r = 0; r < j_.num_rows; ++r) {
      for (int i = j_.rows[r]; i < j_.rows[r + 1]; ++i) {
        if (j_.cols[i] >= ne_) continue;
        const int k = block_of_column_[j_.cols[i]];
        if (block_of_row[r] >= 0 && block_of_row[r] != k) {
          *row = r;
          return false;
        }
        block_of_row[r] = k;
      }
      if (block_of_row[r] >= 0) ++count[block_of_row[r] + 1];
    }
    for (int k = 0; k < nb; ++k) count[k + 1] += count[k];
    row_start_ = count;
    rows_.assign(row_start_[nb], 0);
    for (int r = 0; r < j_.num_rows; ++r) {
      if (block_of_row[r] >= 0)
        rows_[count[block_of_row[r]]++] = r;
      else
        free_rows_.push_back(r);
    }
    return true;
  }

  // The reduced columns of each eliminated block's rows, and of each row on no
  // eliminated block: what couples the reduced columns (PartitionReducedColumns).
  void Couplings(std::vector<std::vector<int>>* points,
                 std::vector<std::vector<int>>* rows) {
    points->assign(first_.size(), {});
    for (size_t k = 0; k < first_.size(); ++k)
      Touched(static_cast<int>(k), &(*points)[k], &local_);
    rows->clear();
    for (int r : free_rows_) {
      rows->emplace_back();
      for (int i = j_.rows[r]; i < j_.rows[r + 1]; ++i)
        if (j_.cols[i] >= ne_) rows->back().push_back(j_.cols[i] - ne_);
    }
  }

  // Adds every row's reduced-column outer product (scaled) to s.
  void AddReducedInformation(PartitionedReducedSystem* s) const {
    for (int r = 0; r < j_.num_rows; ++r) AddRow(r, 1.0, s);
  }

  // Takes the reduced-column outer products of block k's rows out of s again (the rows
  // of a dropped block).
  void RemoveRowsInformation(int k, PartitionedReducedSystem* s) const {
    for (int q = row_start_[k]; q < row_start_[k + 1]; ++q) AddRow(rows_[q], -1.0, s);
  }

  // The reduced columns block k's rows touch, ascending. `local` (reduced columns, all
  // -1) is scratch, left as it was found.
  void Touched(int k, std::vector<int>* touched, std::vector<int>* local) const {
    std::vector<int>& slot = *local;
    touched->clear();
    for (int q = row_start_[k]; q < row_start_[k + 1]; ++q) {
      const int r = rows_[q];
      for (int i = j_.rows[r]; i < j_.rows[r + 1]; ++i) {
        const int c = j_.cols[i] - ne_;
        if (c >= 0 && slot[c] < 0) {
          slot[c] = 0;
          touched->push_back(c);
        }
      }
    }
    std::sort(touched->begin(), touched->end());
    for (int c : *touched) slot[c] = -1;
  }

  // Const, with its scratch in *p: the marginals' threads each build their own points.
  void Build(int k, PointSystem* p) const {
    const int e = size_[k], first = first_[k];
    if (p->local.empty()) p->local.assign(j_.num_cols - ne_, -1);
    std::vector<int>& slot = p->local;
    Touched(k, &p->touched, &slot);
    for (size_t t = 0; t < p->touched.size(); ++t) slot[p->touched[t]] = static_cast<int>(t);
    p->w = SmallMatrix::Zero(e, e);
    p->b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p->touched.size()), e);
    double ev[kMaxBlock];
    for (int q = row_start_[k]; q < row_start_[k + 1]; ++q) {
      const int r = rows_[q];
      std::fill(ev, ev + e, 0.0);
      for (int i = j_.rows[r]; i < j_.rows[r + 1]; ++i)
        if (j_.cols[i] < ne_) ev[j_.cols[i] - first] = j_.values[i] * scale_[j_.cols[i]];
      for (int a = 0; a < e; ++a)
        for (int b = 0; b < e; ++b) p->w(a, b) += ev[a] * ev[b];
      for (int i = j_.rows[r]; i < j_.rows[r + 1]; ++i) {
        if (j_.cols[i] < ne_) continue;
        const double v = j_.values[i] * scale_[j_.cols[i]];
        const int t = slot[j_.cols[i] - ne_];
        for (int a = 0; a < e; ++a) p->b(t, a) += v * ev[a];
      }
    }
    for (int c : p->touched) slot[c] = -1;
  }

  int blocks() const { return static_cast<int>(first_.size()); }

 private:
  // sign * the row's reduced-column outer product (scaled) into s's lower triangle.
  void AddRow(int r, double sign, PartitionedReducedSystem* s) const {
    f_.clear();
    for (int i = j_.rows[r]; i < j_.rows[r + 1]; ++i)
      if (j_.cols[i] >= ne_)
        f_.emplace_back(j_.cols[i] - ne_, j_.values[i] * scale_[j_.cols[i]]);
    int part = 0;
    for (const auto& entry : f_) {
      const int p = s->partition().part_of_column[entry.first];
      if (p >= 0) {
        part = p;
        break;
      }
    }
    for (const auto& [a, va] : f_)
      for (const auto& [b, vb] : f_)
        if (b <= a) s->Cell(part, a, b) += sign * va * vb;
  }

  const ceres::CRSMatrix& j_;
  const int ne_;
  const std::vector<int>& block_of_column_;
  const std::vector<int>& first_;
  const std::vector<int>& size_;
  const Eigen::VectorXd& scale_;
  std::vector<int> local_;  // reduced column -> index in the current point's list
  std::vector<int> row_start_, rows_;  // rows of block k: rows_[row_start_[k]...]
  std::vector<int> free_rows_;         // rows on no eliminated block
  mutable std::vector<std::pair<int, double>> f_;
};

// W^-1 of a scaled point block and a root R of it (W^-1 = R R^T), or false with its
// condition number.
bool InvertPoint(const SmallMatrix& w, double max_condition, SmallMatrix* inv,
                 SmallMatrix* root, double* condition) {
  Eigen::SelfAdjointEigenSolver<SmallMatrix> eig(w);
  const double lo = eig.eigenvalues()[0], hi = eig.eigenvalues()[w.rows() - 1];
  *condition = lo > 0.0 ? hi / lo : INFINITY;
  if (!(lo > 0.0) || *condition > max_condition) return false;
  *root = eig.eigenvectors() * eig.eigenvalues().cwiseInverse().cwiseSqrt().asDiagonal();
  *inv = *root * root->transpose();
  return true;
}

// Points whose rows touch every column of their part, a batch at a time: one symmetric
// product (S -= X X^T, X = [B_k R_k ...]) or one matrix product (S^-1 [G_k ...]) per
// batch instead of one per point, at the machine's product rate (docs/performance.md).
constexpr int kBatchPoints = 64;

}  // namespace

bool SchurMarginalCovariances(ceres::Problem* problem, const SchurCovarianceInput& input,
                              const CovarianceOptions& options, SchurCovariances* out,
                              std::string* error) {
  *out = SchurCovariances{};
  const auto name = [&](size_t k) {
    return k < input.eliminated_names.size() ? input.eliminated_names[k]
                                             : "block #" + std::to_string(k);
  };
  std::unordered_map<const double*, int> eliminated_index;
  std::vector<double*> columns;  // the Jacobian's blocks: eliminated, then reduced
  std::vector<int> first, size, block_of_column;
  for (size_t k = 0; k < input.eliminated.size(); ++k) {
    double* b = const_cast<double*>(input.eliminated[k]);
    if (!problem->HasParameterBlock(b) || problem->IsParameterBlockConstant(b)) {
      *error = "covariance: " + name(k) + " is not a free parameter block of the problem";
      return false;
    }
    const int tangent = problem->ParameterBlockTangentSize(b);
    if (tangent > kMaxBlock || !eliminated_index.emplace(b, static_cast<int>(k)).second) {
      *error = "covariance: " + name(k) + " is listed twice or has over 6 parameters";
      return false;
    }
    first.push_back(static_cast<int>(block_of_column.size()));
    size.push_back(tangent);
    block_of_column.insert(block_of_column.end(), tangent, static_cast<int>(k));
    columns.push_back(b);
  }
  const int ne = static_cast<int>(block_of_column.size());
  std::unordered_map<const double*, std::pair<int, int>> reduced_column;  // first, size
  std::vector<double*> all;
  problem->GetParameterBlocks(&all);
  int nf = 0;
  for (double* b : all) {
    if (problem->IsParameterBlockConstant(b) || eliminated_index.count(b)) continue;
    const int tangent = problem->ParameterBlockTangentSize(b);
    reduced_column[b] = {nf, tangent};
    nf += tangent;
    columns.push_back(b);
  }
  out->reduced_columns = nf;
  ceres::CRSMatrix j;
  if (!EvaluateJacobianCrs(problem, columns, options.threads, &j)) {
    *error = "covariance: the problem cannot be evaluated at the solution";
    return false;
  }

  // Jacobi scaling: every column to unit information (radians next to metres).
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(j.num_cols);
  for (size_t i = 0; i < j.values.size(); ++i) scale[j.cols[i]] += j.values[i] * j.values[i];
  for (int c = 0; c < j.num_cols; ++c) {
    if (!(scale[c] > 0.0) && c < ne && input.drop_singular) {
      scale[c] = 1.0;  // its W_k is singular: the block is dropped below
      continue;
    }
    if (!(scale[c] > 0.0)) {
      *error = "covariance: rank-deficient (" +
               (c < ne ? name(block_of_column[c]) : std::string("a reduced parameter")) +
               " has no information at all)";
      return false;
    }
    scale[c] = 1.0 / std::sqrt(scale[c]);
  }

  SchurWorker worker(j, ne, block_of_column, first, size, scale);
  int row = 0;
  if (!worker.GroupRows(&row)) {
    *error = "covariance: residual row " + std::to_string(row) +
             " couples two eliminated blocks (no Schur elimination)";
    return false;
  }
  // The reduced system by parts: one dense part, unless the points split the reduced
  // columns into groups that share only a few (the passes of a campaign).
  PartitionedReducedSystem s([&]() {
    std::vector<std::vector<int>> point_columns, couplings;
    worker.Couplings(&point_columns, &couplings);
    return PartitionReducedColumns(nf, point_columns, couplings);
  }());
  const ReducedPartition& parts = s.partition();
  const int largest = s.LargestPart();
  out->reduced_parts = parts.parts();
  out->reduced_shared = parts.shared;
  out->largest_part = largest;
  if (largest > options.max_dense_columns) {
    *error = "covariance: the reduced system has " + std::to_string(nf) + " columns" +
             (parts.parts() > 1 ? ", its largest part " + std::to_string(largest) : "") +
             " (dense limit " + std::to_string(options.max_dense_columns) + ")";
    return false;
  }
  worker.AddReducedInformation(&s);
  PointSystem p;
  SmallMatrix w_inv, root;
  Eigen::MatrixXd g, m, x, batch(largest, kMaxBlock * kBatchPoints);
  Eigen::Index filled = 0;    // columns of `batch` in use
  int batch_part = 0;         // the part they belong to
  const auto flush = [&]() {  // the part's lower triangle only; the upper is copied later
    if (filled > 0)
      s.Matrix(batch_part)
          .selfadjointView<Eigen::Lower>()
          .rankUpdate(batch.topLeftCorner(s.PartColumns(batch_part), filled), -1.0);
    filled = 0;
  };
  // Appends `product` (a point's B_k times a 3x3 factor, rows in `touched` order) to a
  // batch at column *at, its rows in the part's order.
  const auto append_to = [&](const Eigen::MatrixXd& product, int part,
                             const std::vector<int>& touched, Eigen::MatrixXd* to,
                             Eigen::Index* at) {
    const Eigen::Index e = product.cols();
    if (parts.shared == 0) {  // no shared columns: a part's own order is ascending
      to->block(0, *at, product.rows(), e) = product;
    } else {
      for (size_t t = 0; t < touched.size(); ++t)
        to->block(s.PartIndex(part, touched[t]), *at, 1, e) = product.row(t);
    }
    *at += e;
  };
  double condition = 0.0;
  std::vector<bool> dropped(input.eliminated.size(), false);
  for (int k = 0; k < worker.blocks(); ++k) {
    worker.Build(k, &p);
    if (!InvertPoint(p.w, options.max_condition, &w_inv, &root, &condition)) {
      if (!input.drop_singular) {
        *error = "covariance: rank-deficient information of " + name(k) +
                 Figure(" (condition number %.3g after scaling, limit ", condition) +
                 Figure("%.3g)", options.max_condition);
        return false;
      }
      dropped[k] = true;
      out->dropped.emplace_back(k, condition);
      worker.RemoveRowsInformation(k, &s);
      continue;
    }
    const int t = static_cast<int>(p.touched.size()), part = s.PartOf(p.touched);
    if (t == s.PartColumns(part) &&
        t > 0) {  // (an empty product would reach Eigen's kernel with null data)
      if (part != batch_part || filled + p.w.rows() > batch.cols()) flush();
      batch_part = part;
      x.noalias() = p.b * root;
      append_to(x, part, p.touched, &batch, &filled);
    } else {
      g.noalias() = p.b * w_inv;
      m.noalias() = g * p.b.transpose();
      for (int a = 0; a < t; ++a)
        for (int b = 0; b <= a; ++b) s.Cell(part, p.touched[a], p.touched[b]) -= m(a, b);
    }
  }
  flush();
  m.resize(0, 0);

  int failed_columns = 0;
  if (nf > 0 &&
      !s.Invert(options.max_condition, &out->reduced_condition, &failed_columns)) {
    *error = "covariance: rank-deficient reduced system of " +
             (parts.parts() > 1 ? "a part of " + std::to_string(failed_columns) +
                                      " of its " + std::to_string(nf) + " parameters"
                                : std::to_string(nf) + " parameters") +
             Figure(" (estimated condition number %.3g after scaling, ",
                    out->reduced_condition) +
             Figure("limit %.3g)", options.max_condition);
    return false;
  }
  // (S^-1) over columns [fa, fa + ta) x [fb, fb + tb), unscaled.
  const auto inverse_block = [&](int fa, int ta, int fb, int tb) {
    Eigen::MatrixXd c(ta, tb);
    for (int a = 0; a < ta; ++a)
      for (int b = 0; b < tb; ++b) c(a, b) = s.Inverse(fa + a, fb + b);
    return Eigen::MatrixXd(scale.segment(ne + fa, ta).asDiagonal() * c *
                           scale.segment(ne + fb, tb).asDiagonal());
  };

  for (const double* b : input.wanted) {
    if (!problem->HasParameterBlock(const_cast<double*>(b)) || eliminated_index.count(b)) {
      *error = "covariance: a wanted block is not a reduced-system block of the problem";
      return false;
    }
    auto it = reduced_column.find(b);
    if (it == reduced_column.end()) {
      const int ambient = problem->ParameterBlockSize(b);
      out->wanted.push_back(Eigen::MatrixXd::Zero(ambient, ambient));
      continue;
    }
    const auto [f0, tangent] = it->second;
    out->wanted.push_back(
        TangentToAmbientCovariance(problem, b, inverse_block(f0, tangent, f0, tangent)));
  }
  if (input.joint) {
    // The wanted blocks across each other, from the same inverse of S (a block outside
    // the reduced system: zero rows and columns).
    out->joint = JointAmbientCovariance(
        problem, input.wanted, [&](const double* a, const double* b, Eigen::MatrixXd* c) {
          const auto ia = reduced_column.find(a), ib = reduced_column.find(b);
          if (ia == reduced_column.end() || ib == reduced_column.end()) return false;
          const auto [fa, ta] = ia->second;
          const auto [fb, tb] = ib->second;
          *c = inverse_block(fa, ta, fb, tb);
          return true;
        });
  }

  // Each point's marginal W^-1 + G^T S^-1 G (G = B W^-1), in input order.
  out->eliminated.assign(worker.blocks(), Eigen::MatrixXd());
  const auto finish = [&](int k, const Eigen::MatrixXd& c) {
    const Eigen::VectorXd d = scale.segment(first[k], size[k]);
    const Eigen::MatrixXd symmetric = 0.5 * (c + c.transpose());
    out->eliminated[k] = TangentToAmbientCovariance(
        problem, input.eliminated[k], d.asDiagonal() * symmetric * d.asDiagonal());
  };
  const Eigen::Index batch_rows = batch.rows(), batch_cols = batch.cols();
  batch.resize(0, 0);
  // The points in the fixed pieces, one per thread: each point's marginal is its own
  // (nothing is summed across points), so the bits do not depend on the threads.
  const auto marginals = [&](int from, int to) {
    PointSystem q;
    SmallMatrix inv, r;
    double c = 0.0;
    Eigen::MatrixXd gk, y, s_tt, own(batch_rows, batch_cols);
    Eigen::Index used = 0;
    int own_part = 0;
    std::vector<std::pair<int, SmallMatrix>> pending;  // the batch's points and W^-1
    const auto flush_marginals = [&]() {
      if (pending.empty()) return;
      const int n = s.PartColumns(own_part);
      y.noalias() = s.PartInverse(own_part) * own.topLeftCorner(n, used);
      Eigen::Index at = 0;
      for (const auto& [k, w] : pending) {
        const Eigen::Index e = w.rows();
        finish(k, w + own.block(0, at, n, e).transpose() * y.middleCols(at, e));
        at += e;
      }
      pending.clear();
      used = 0;
    };
    for (int k = from; k < to; ++k) {
      if (dropped[k]) continue;
      worker.Build(k, &q);
      InvertPoint(q.w, INFINITY, &inv, &r, &c);  // succeeded in the first pass
      const int t = static_cast<int>(q.touched.size()), part = s.PartOf(q.touched);
      gk.noalias() = q.b * inv;
      if (t == s.PartColumns(part) && t > 0) {
        if (part != own_part || used + q.w.rows() > own.cols()) flush_marginals();
        own_part = part;
        append_to(gk, part, q.touched, &own, &used);
        pending.emplace_back(k, inv);
        continue;
      }
      s.Gather(part, q.touched, &s_tt);
      finish(k, inv + gk.transpose() * (s_tt * gk));
    }
    flush_marginals();
  };
  ForEachFixedPiece(options.threads, [&](int piece) {
    const auto [from, to] = PieceRange(worker.blocks(), piece);
    marginals(static_cast<int>(from), static_cast<int>(to));
  });
  return true;
}

}  // namespace boresight
