// The batched Schur normal equations (see schur_normal_equations.h).
#include "ba/estimation/schur_normal_equations.h"

#include <ceres/cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <limits>
#include <map>
#include <unordered_map>

namespace boresight {
namespace {

// Points a batch stacks: 3 x 64 = 192 columns, where a 604-row symmetric product runs
// at its full rate (bench/schur_limit_bench.cc, BM_BlockedProduct).
constexpr int kBatchPoints = 64;
constexpr int kMaxPointSize = 6;

using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
                                  kMaxPointSize, kMaxPointSize>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxPointSize, 1>;

bool HasBounds(const ceres::Problem& problem, double* b, int size) {
  const double lowest = -std::numeric_limits<double>::max();
  const double highest = std::numeric_limits<double>::max();
  for (int i = 0; i < size; ++i)
    if (problem.GetParameterLowerBound(b, i) > lowest ||
        problem.GetParameterUpperBound(b, i) < highest)
      return true;
  return false;
}

}  // namespace

bool SchurNormalEquations::Init(ceres::Problem* problem,
                                const std::vector<double*>& eliminated, std::string* why,
                                int max_part_columns) {
  std::unordered_map<const double*, int> point_of, block_of;
  point_of.reserve(eliminated.size());
  for (double* b : eliminated) {
    if (!problem->HasParameterBlock(b) || problem->IsParameterBlockConstant(b)) {
      *why = "an eliminated block is not a free block of the problem";
      return false;
    }
    Point p;
    p.block.values = b;
    p.block.ambient = problem->ParameterBlockSize(b);
    p.block.tangent = problem->ParameterBlockTangentSize(b);
    p.block.manifold = problem->GetManifold(b);
    if (p.block.tangent < 1 || p.block.tangent > kMaxPointSize ||
        !point_of.emplace(b, static_cast<int>(points_.size())).second) {
      *why = "an eliminated block is listed twice or has 0 or over 6 tangent parameters";
      return false;
    }
    if (HasBounds(*problem, b, p.block.ambient)) {
      *why = "an eliminated block has bounds";
      return false;
    }
    points_.push_back(p);
  }
  std::vector<double*> all;
  problem->GetParameterBlocks(&all);
  for (double* b : all) {
    if (problem->IsParameterBlockConstant(b) || point_of.count(b)) continue;
    Block r;
    r.values = b;
    r.ambient = problem->ParameterBlockSize(b);
    r.tangent = problem->ParameterBlockTangentSize(b);
    r.manifold = problem->GetManifold(b);
    if (HasBounds(*problem, b, r.ambient)) {
      *why = "a parameter block has bounds";
      return false;
    }
    if (r.tangent == 0) continue;  // every component held: a constant in effect
    r.column = nf_;
    nf_ += r.tangent;
    block_of.emplace(b, static_cast<int>(reduced_.size()));
    reduced_.push_back(r);
  }
  for (Point& p : points_) {
    p.block.column = nf_ + ne_;
    ne_ += p.block.tangent;
  }

  std::vector<ceres::ResidualBlockId> ids;
  problem->GetResidualBlocks(&ids);
  residuals_.resize(ids.size());
  std::vector<double*> blocks;
  size_t max_params = 0;
  for (size_t i = 0; i < ids.size(); ++i) {
    Residual& r = residuals_[i];
    r.cost = problem->GetCostFunctionForResidualBlock(ids[i]);
    r.loss = problem->GetLossFunctionForResidualBlock(ids[i]);
    residual_rows_ += r.cost->num_residuals();
    problem->GetParameterBlocksForResidualBlock(ids[i], &blocks);
    max_params = std::max(max_params, blocks.size());
    r.first = static_cast<uint32_t>(params_.size());
    r.count = static_cast<uint32_t>(blocks.size());
    int point = -1;
    for (double* b : blocks) {
      Param q;
      q.values = b;
      if (auto it = point_of.find(b); it != point_of.end()) {
        if (point >= 0) {
          *why = "a residual touches two eliminated blocks";
          return false;
        }
        point = it->second;
        q.block = kPoint;
      } else if (auto jt = block_of.find(b); jt != block_of.end()) {
        q.block = jt->second;
      }
      params_.push_back(q);
    }
    if (point >= 0)
      points_[point].residuals.push_back(static_cast<int>(i));
    else
      free_residuals_.push_back(static_cast<int>(i));
  }

  // The reduced blocks each point's residuals touch (ascending), and the reduced
  // columns they and the point-free residuals couple: the partition of U and S.
  std::vector<std::vector<int>> touched(points_.size());
  std::vector<std::vector<int>> point_columns(points_.size()), couplings;
  const auto columns_of = [&](const std::vector<int>& blocks, std::vector<int>* out) {
    for (int b : blocks)
      for (int c = 0; c < reduced_[b].tangent; ++c)
        out->push_back(reduced_[b].column + c);
  };
  for (size_t k = 0; k < points_.size(); ++k) {
    std::vector<int>& t = touched[k];
    for (int i : points_[k].residuals)
      for (uint32_t j = 0; j < residuals_[i].count; ++j)
        if (const Param& q = params_[residuals_[i].first + j]; q.block >= 0)
          t.push_back(q.block);
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    columns_of(t, &point_columns[k]);
  }
  for (int i : free_residuals_) {
    std::vector<int> blocks;
    for (uint32_t j = 0; j < residuals_[i].count; ++j)
      if (const Param& q = params_[residuals_[i].first + j]; q.block >= 0)
        blocks.push_back(q.block);
    couplings.emplace_back();
    columns_of(blocks, &couplings.back());
  }
  u_ = PartitionedReducedSystem(PartitionReducedColumns(nf_, point_columns, couplings));
  point_columns.clear();
  point_columns.shrink_to_fit();
  couplings.clear();
  if (u_.LargestPart() > max_part_columns) {
    *why = "the reduced system's largest part has " + std::to_string(u_.LargestPart()) +
           " columns (of " + std::to_string(nf_) + " in " +
           std::to_string(u_.partition().parts()) + " parts), over the dense limit of " +
           std::to_string(max_part_columns);
    return false;
  }
  const ReducedPartition& partition = u_.partition();
  for (Block& b : reduced_) {
    b.part = partition.part_of_column[b.column];
    const int i = partition.index[b.column];
    b.row = i >= 0 ? i : -1 - i;
  }

  // Groups: points of one tangent size touching the same reduced blocks, the blocks in
  // the order of their rows in the part (the column order when there is one part).
  std::map<std::pair<int, std::vector<int>>, int> group_of;
  std::vector<int> local(reduced_.size(), -1);
  size_t c_size = 0, w_size = 0;
  for (size_t k = 0; k < points_.size(); ++k) {
    Point& p = points_[k];
    auto [it, added] = group_of.emplace(std::make_pair(p.block.tangent, touched[k]),
                                        static_cast<int>(groups_.size()));
    if (added) {
      Group g;
      g.blocks = touched[k];
      std::vector<int> columns;
      columns_of(g.blocks, &columns);
      g.part = u_.PartOf(columns);
      std::sort(g.blocks.begin(), g.blocks.end(), [&](int a, int b) {
        return Row(reduced_[a], g.part) < Row(reduced_[b], g.part);
      });
      for (int b : g.blocks)
        for (int c = 0; c < reduced_[b].tangent; ++c) {
          g.columns.push_back(reduced_[b].column + c);
          g.rows.push_back(Row(reduced_[b], g.part) + c);
        }
      groups_.push_back(std::move(g));
    }
    touched[k].clear();
    touched[k].shrink_to_fit();
    p.group = it->second;
    Group& g = groups_[p.group];
    g.points.push_back(static_cast<int>(k));
    int row = 0;
    for (int b : g.blocks) {
      local[b] = row;
      row += reduced_[b].tangent;
    }
    for (int i : p.residuals)
      for (uint32_t j = 0; j < residuals_[i].count; ++j)
        if (Param& q = params_[residuals_[i].first + j]; q.block >= 0)
          q.local = local[q.block];
    p.c_offset = c_size;
    c_size += g.columns.size() * p.block.tangent;
    p.w_offset = w_size;
    w_size += p.block.tangent * p.block.tangent;
  }
  c_.assign(c_size, 0.0);
  w_.assign(w_size, 0.0);
  g_e_.assign(ne_, 0.0);
  l_.assign(w_size, 0.0);
  g_f_.resize(nf_);
  s_ = u_;
  s_other_ = u_;
  for (Workspace& ws : pieces_) {
    ws.params.resize(max_params);
    ws.u = u_;
    ws.g_f.resize(nf_);
  }
  plus_jacobian_.resize(reduced_.size());
  return true;
}

template <typename F>
bool SchurNormalEquations::ForEachResidualOf(int piece, F f) const {
  const auto [from, to] = PieceRange(points_.size(), piece);
  for (size_t k = from; k < to; ++k)
    for (int i : points_[k].residuals)
      if (!f(residuals_[i], static_cast<int>(k))) return false;
  if (piece == kPieces - 1)
    for (int i : free_residuals_)
      if (!f(residuals_[i], -1)) return false;
  return true;
}

bool SchurNormalEquations::EvaluateResidual(const Residual& r, int point, bool jacobians,
                                            Workspace* ws) const {
  const Param* params = params_.data() + r.first;
  for (uint32_t i = 0; i < r.count; ++i) {
    const Param& q = params[i];
    TangentParameter& t = ws->params[i];
    t.values = q.values;
    t.wanted = q.block != -1;
    if (!t.wanted) continue;
    const Block& b = q.block >= 0 ? reduced_[q.block] : points_[point].block;
    t.ambient = b.ambient;
    t.tangent = b.tangent;
    t.manifold = b.manifold;
    // A reduced block's PlusJacobian once a linearization; a point's here.
    t.plus = q.block >= 0 && b.manifold ? &plus_jacobian_[q.block] : nullptr;
  }
  if (!ws->eval.Evaluate(*r.cost, r.loss, ws->params.data(), static_cast<int>(r.count),
                         jacobians))
    return false;
  ws->cost = ws->eval.half_rho();
  return true;
}

// Plain loops: the blocks are 1 to 7 wide and 2 or 3 rows deep, where Eigen's
// dynamic-size products cost more in dispatch than in arithmetic.
void SchurNormalEquations::AccumulateResidual(const Residual& r, int k, Workspace* ws) {
  const int nr = r.cost->num_residuals();
  const double* res = ws->eval.residual();
  const Param* params = params_.data() + r.first;
  if (k >= 0) {
    const Point& p = points_[k];
    const int e = p.block.tangent;
    const int m = static_cast<int>(groups_[p.group].columns.size());
    const double* je = nullptr;
    for (uint32_t i = 0; i < r.count; ++i)
      if (params[i].block == kPoint) je = ws->eval.jacobian(i);
    double* w = w_.data() + p.w_offset;
    double* ge = g_e_.data() + (p.block.column - nf_);
    double* c = c_.data() + p.c_offset;
    for (int row = 0; row < nr; ++row) {
      const double* er = je + row * e;
      for (int b = 0; b < e; ++b) {
        ge[b] += er[b] * res[row];
        for (int a = 0; a < e; ++a) w[a + b * e] += er[a] * er[b];
      }
    }
    for (uint32_t i = 0; i < r.count; ++i) {
      const Param& q = params[i];
      if (q.block < 0) continue;
      const int t = reduced_[q.block].tangent;
      const double* f = ws->eval.jacobian(i);
      for (int row = 0; row < nr; ++row)
        for (int j = 0; j < e; ++j) {
          const double ej = je[row * e + j];
          double* cj = c + static_cast<size_t>(j) * m + q.local;
          for (int a = 0; a < t; ++a) cj[a] += f[row * t + a] * ej;
        }
    }
  }
  // U's entries go to the residual's part: its point's, else that of a block it
  // touches outside the shared columns (the partition puts all of them in one part).
  int part = k >= 0 ? groups_[points_[k].group].part : 0;
  if (k < 0)
    for (uint32_t i = 0; i < r.count; ++i)
      if (params[i].block >= 0 && reduced_[params[i].block].part >= 0) {
        part = reduced_[params[i].block].part;
        break;
      }
  Eigen::MatrixXd& um = ws->u.Matrix(part);
  double* u = um.data();
  const size_t stride = static_cast<size_t>(um.rows());
  for (uint32_t i = 0; i < r.count; ++i) {
    const Param& qa = params[i];
    if (qa.block < 0) continue;
    const Block& ba = reduced_[qa.block];
    const int ra = Row(ba, part);
    const double* fa = ws->eval.jacobian(i);
    for (int row = 0; row < nr; ++row)
      for (int a = 0; a < ba.tangent; ++a)
        ws->g_f[ba.column + a] += fa[row * ba.tangent + a] * res[row];
    for (uint32_t j = 0; j < r.count; ++j) {
      const Param& qb = params[j];
      if (qb.block < 0) continue;
      const Block& bb = reduced_[qb.block];
      const int rb = Row(bb, part);
      if (rb > ra) continue;  // the lower triangle only
      const double* fb = ws->eval.jacobian(j);
      for (int row = 0; row < nr; ++row)
        for (int b = 0; b < bb.tangent; ++b) {
          const double fbv = fb[row * bb.tangent + b];
          double* col = u + static_cast<size_t>(rb + b) * stride + ra;
          for (int a = 0; a < ba.tangent; ++a) col[a] += fa[row * ba.tangent + a] * fbv;
        }
    }
  }
}

bool SchurNormalEquations::Cost(double* cost) {
  // The same pieces and order as Linearize, so equal states give equal bits.
  ForEachFixedPiece(threads_, [&](int piece) {
    Workspace& ws = pieces_[piece];
    ws.sum = 0.0;
    ws.ok = ForEachResidualOf(piece, [&](const Residual& r, int k) {
      if (!EvaluateResidual(r, k, false, &ws)) return false;
      ws.sum += ws.cost;
      return true;
    });
  });
  double sum = 0.0;
  for (int piece = 0; piece < kPieces; ++piece) {
    if (!pieces_[piece].ok) return false;
    sum += pieces_[piece].sum;
  }
  *cost = sum;
  return true;
}

bool SchurNormalEquations::Linearize(double* cost) {
  std::fill(w_.begin(), w_.end(), 0.0);
  std::fill(g_e_.begin(), g_e_.end(), 0.0);
  std::fill(c_.begin(), c_.end(), 0.0);
  for (size_t b = 0; b < reduced_.size(); ++b) {
    const Block& r = reduced_[b];
    if (!r.manifold) continue;
    plus_jacobian_[b].resize(r.ambient, r.tangent);
    if (!r.manifold->PlusJacobian(r.values, plus_jacobian_[b].data())) return false;
  }
  ForEachFixedPiece(threads_, [&](int piece) {
    Workspace& ws = pieces_[piece];
    ws.u.SetZero();
    ws.g_f.setZero();
    ws.sum = 0.0;
    ws.ok = ForEachResidualOf(piece, [&](const Residual& r, int k) {
      if (!EvaluateResidual(r, k, true, &ws)) return false;
      ws.sum += ws.cost;
      AccumulateResidual(r, k, &ws);
      return true;
    });
  });
  double sum = 0.0;
  u_.SetZero();
  g_f_.setZero();
  for (int piece = 0; piece < kPieces; ++piece) {
    if (!pieces_[piece].ok) return false;
    sum += pieces_[piece].sum;
    u_.AddLower(pieces_[piece].u);
    g_f_ += pieces_[piece].g_f;
  }
  *cost = sum;
  gradient_.resize(nf_ + ne_);
  Eigen::VectorXd h(nf_ + ne_);  // diag(J^T J), unscaled
  gradient_.head(nf_) = g_f_;
  h.head(nf_) = u_.Diagonal();
  for (const Point& p : points_) {
    const int e = p.block.tangent;
    Eigen::Map<const Eigen::MatrixXd> w(w_.data() + p.w_offset, e, e);
    gradient_.segment(p.block.column, e) =
        Eigen::Map<const Eigen::VectorXd>(g_e_.data() + (p.block.column - nf_), e);
    h.segment(p.block.column, e) = w.diagonal();
  }
  if (!scaled_) {
    scale_ = (1.0 + h.array().sqrt()).inverse().matrix();
    scaled_ = true;
  }
  diagonal_ = (scale_.array().square() * h.array()).matrix();
  return true;
}

bool SchurNormalEquations::Solve(const Eigen::VectorXd& d, Eigen::VectorXd* y) {
  const Eigen::VectorXd sf = scale_.head(nf_);
  // S = scaled U + D, part by part; a shared column's D once (in part 0).
  const ReducedPartition& partition = u_.partition();
  for (int part = 0; part < partition.parts(); ++part) {
    const std::vector<int>& columns = u_.ColumnsOf(part);
    const Eigen::MatrixXd& u = u_.Matrix(part);
    Eigen::MatrixXd& s = s_.Matrix(part);
    const int n = static_cast<int>(columns.size());
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i) s(i, j) = sf[columns[i]] * u(i, j) * sf[columns[j]];
    const int own = part == 0 ? n : partition.part_size[part];
    for (int i = 0; i < own; ++i) s(i, i) += d[columns[i]];
  }
  Eigen::VectorXd b = -(sf.array() * g_f_.array()).matrix();

  // Each group's points in the fixed pieces (as Linearize), one thread a piece over all
  // groups: piece 0 updates S itself, the other its own copy, and each its own share of
  // b; the copies are added in a fixed order, so the bits do not depend on the threads.
  s_other_.SetZero();
  ForEachFixedPiece(threads_, [&](int piece) {
    SolveSpace& sp = solve_pieces_[piece];
    PartitionedReducedSystem& mine = piece == 0 ? s_ : s_other_;
    sp.ok = true;
    sp.b.setZero(nf_);
    for (const Group& g : groups_) {
      const int m = static_cast<int>(g.columns.size());
      // Rows ascending and distinct: every row of the part's matrix, in order.
      const bool all = m == u_.PartColumns(g.part);
      sp.sg.resize(m);
      for (int a = 0; a < m; ++a) sp.sg[a] = sf[g.columns[a]];
      const int e = points_[g.points.front()].block.tangent;
      if (!all) sp.partial.setZero(m, m);
      Eigen::MatrixXd& target = all ? mine.Matrix(g.part) : sp.partial;
      sp.bg.setZero(m);
      sp.batch.resize(m, static_cast<Eigen::Index>(e) * kBatchPoints);
      sp.h_batch.resize(static_cast<Eigen::Index>(e) * kBatchPoints);
      int filled = 0;
      const auto flush = [&]() {
        // A group touching no reduced column (m = 0) has no product: an empty one would
        // reach Eigen's kernel with null data.
        if (filled == 0 || m == 0) {
          filled = 0;
          return;
        }
        const auto gb = sp.batch.leftCols(static_cast<Eigen::Index>(e) * filled);
        target.selfadjointView<Eigen::Lower>().rankUpdate(gb, -1.0);
        sp.bg.noalias() += gb * sp.h_batch.head(static_cast<Eigen::Index>(e) * filled);
        filled = 0;
      };
      const auto [from, to] = PieceRange(g.points.size(), piece);
      for (size_t q = from; q < to; ++q) {
        const Point& p = points_[g.points[q]];
        const SmallVector se = scale_.segment(p.block.column, e);
        Eigen::Map<const Eigen::MatrixXd> w(w_.data() + p.w_offset, e, e);
        SmallMatrix ws = se.asDiagonal() * w * se.asDiagonal();
        ws.diagonal() += d.segment(p.block.column, e);
        Eigen::LLT<SmallMatrix> llt(ws);
        if (llt.info() != Eigen::Success) {
          sp.ok = false;
          return;
        }
        Eigen::Map<Eigen::MatrixXd> l(l_.data() + p.w_offset, e, e);
        l = llt.matrixL();
        Eigen::Map<const Eigen::MatrixXd> c(c_.data() + p.c_offset, m, e);
        auto slot = sp.batch.middleCols(static_cast<Eigen::Index>(e) * filled, e);
        // G_k = C_s L^-T, h_k = L^-1 g_s.
        if (m > 0) {
          slot = sp.sg.asDiagonal() * c * se.asDiagonal();
          l.transpose().triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(
              slot);
        }
        auto h = sp.h_batch.segment(static_cast<Eigen::Index>(e) * filled, e);
        h = se.cwiseProduct(
            Eigen::Map<const Eigen::VectorXd>(g_e_.data() + (p.block.column - nf_), e));
        l.triangularView<Eigen::Lower>().solveInPlace(h);
        if (++filled == kBatchPoints) flush();
      }
      flush();
      for (int a = 0; a < m; ++a) sp.b[g.columns[a]] += sp.bg[a];
      if (!all) {
        Eigen::MatrixXd& s = mine.Matrix(g.part);
        for (int bcol = 0; bcol < m; ++bcol)
          for (int a = bcol; a < m; ++a)
            s(g.rows[a], g.rows[bcol]) += sp.partial(a, bcol);
      }
    }
  });
  for (const SolveSpace& sp : solve_pieces_) {
    if (!sp.ok) return false;
    b += sp.b;
  }
  s_.AddLower(s_other_);

  y->resize(nf_ + ne_);
  Eigen::VectorXd yf;
  if (!s_.Solve(b, threads_, &yf)) return false;
  y->head(nf_) = yf;
  // Each point: y_k = -(W_k + D_k)^-1 (g_s,k + C_s,k^T y_f).
  const Eigen::VectorXd z = sf.cwiseProduct(y->head(nf_));
  Eigen::VectorXd zg;
  for (const Group& g : groups_) {
    const int m = static_cast<int>(g.columns.size());
    zg.resize(m);
    for (int a = 0; a < m; ++a) zg[a] = z[g.columns[a]];
    for (int k : g.points) {
      const Point& p = points_[k];
      const int e = p.block.tangent;
      const SmallVector se = scale_.segment(p.block.column, e);
      Eigen::Map<const Eigen::MatrixXd> c(c_.data() + p.c_offset, m, e);
      Eigen::Map<const Eigen::MatrixXd> l(l_.data() + p.w_offset, e, e);
      SmallVector v =
          Eigen::Map<const Eigen::VectorXd>(g_e_.data() + (p.block.column - nf_), e);
      if (m > 0) v.noalias() += c.transpose() * zg;
      v = se.cwiseProduct(v);
      l.triangularView<Eigen::Lower>().solveInPlace(v);
      l.transpose().triangularView<Eigen::Upper>().solveInPlace(v);
      y->segment(p.block.column, e) = -v;
    }
  }
  return y->allFinite();
}

double SchurNormalEquations::ModelCostChange(const Eigen::VectorXd& y) const {
  const Eigen::VectorXd delta = scale_.cwiseProduct(y);
  const Eigen::VectorXd df = delta.head(nf_);
  double quadratic = u_.Quadratic(df);
  Eigen::VectorXd dg;
  for (const Group& g : groups_) {
    const int m = static_cast<int>(g.columns.size());
    dg.resize(m);
    for (int a = 0; a < m; ++a) dg[a] = df[g.columns[a]];
    for (int k : g.points) {
      const Point& p = points_[k];
      const int e = p.block.tangent;
      Eigen::Map<const Eigen::MatrixXd> c(c_.data() + p.c_offset, m, e);
      Eigen::Map<const Eigen::MatrixXd> w(w_.data() + p.w_offset, e, e);
      const auto dk = delta.segment(p.block.column, e);
      if (m > 0) quadratic += 2.0 * dk.dot(c.transpose() * dg);
      quadratic += dk.dot(w * dk);
    }
  }
  return -(gradient_.dot(delta) + 0.5 * quadratic);
}

void SchurNormalEquations::Save(std::vector<double>* x) const {
  x->clear();
  for (const Block& b : reduced_) x->insert(x->end(), b.values, b.values + b.ambient);
  for (const Point& p : points_)
    x->insert(x->end(), p.block.values, p.block.values + p.block.ambient);
}

void SchurNormalEquations::Restore(const std::vector<double>& x) {
  size_t at = 0;
  for (const Block& b : reduced_) {
    std::copy(x.begin() + at, x.begin() + at + b.ambient, b.values);
    at += b.ambient;
  }
  for (const Point& p : points_) {
    std::copy(x.begin() + at, x.begin() + at + p.block.ambient, p.block.values);
    at += p.block.ambient;
  }
}

bool SchurNormalEquations::Plus(const std::vector<double>& x,
                                const Eigen::VectorXd& delta) {
  size_t at = 0;
  const auto plus = [&](const Block& b) {
    const double* from = x.data() + at;
    at += b.ambient;
    if (b.manifold) return b.manifold->Plus(from, delta.data() + b.column, b.values);
    for (int i = 0; i < b.ambient; ++i) b.values[i] = from[i] + delta[b.column + i];
    return true;
  };
  for (const Block& b : reduced_)
    if (!plus(b)) return false;
  for (const Point& p : points_)
    if (!plus(p.block)) return false;
  return true;
}

}  // namespace boresight
