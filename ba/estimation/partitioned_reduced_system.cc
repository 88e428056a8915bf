// The parts of the reduced system and their inverses (see partitioned_reduced_system.h).
#include "ba/estimation/partitioned_reduced_system.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "ba/estimation/fixed_pieces.h"

namespace boresight {
namespace {

int Root(std::vector<int>* parent, int a) {
  while ((*parent)[a] != a) a = (*parent)[a] = (*parent)[(*parent)[a]];
  return a;
}

// Lower triangle -> symmetric.
void Symmetrize(Eigen::MatrixXd* m) {
  m->triangularView<Eigen::StrictlyUpper>() = m->transpose();
}

}  // namespace

ReducedPartition PartitionReducedColumns(int nf,
                                         const std::vector<std::vector<int>>& points,
                                         const std::vector<std::vector<int>>& couplings) {
  std::vector<int> touches(nf, 0);
  for (const auto& list : points)
    for (int c : list) ++touches[c];
  std::vector<bool> shared(nf);
  for (int c = 0; c < nf; ++c)
    shared[c] = 2 * static_cast<size_t>(touches[c]) > points.size();
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  const auto join = [&](const std::vector<int>& list) {
    int first = -1;
    for (int c : list) {
      if (shared[c]) continue;
      if (first < 0) {
        first = Root(&parent, c);
        continue;
      }
      const int r = Root(&parent, c);
      if (r != first) parent[r] = first;
    }
  };
  for (const auto& list : points) join(list);
  for (const auto& list : couplings) join(list);

  ReducedPartition p;
  p.part_of_column.assign(nf, -1);
  std::vector<int> part_of_root(nf, -1);
  for (int c = 0; c < nf; ++c) {
    if (shared[c]) continue;
    int& part = part_of_root[Root(&parent, c)];
    if (part < 0) {
      part = p.parts();
      p.part_size.push_back(0);
    }
    p.part_of_column[c] = part;
  }
  p.index.assign(nf, 0);
  if (p.parts() <= 1) {  // one dense part in natural order
    p.part_of_column.assign(nf, 0);
    std::iota(p.index.begin(), p.index.end(), 0);
    p.part_size.assign(1, nf);
    p.shared = 0;
    return p;
  }
  for (int c = 0; c < nf; ++c) {
    if (p.part_of_column[c] >= 0) p.index[c] = p.part_size[p.part_of_column[c]]++;
  }
  for (int c = 0; c < nf; ++c)
    if (p.part_of_column[c] < 0) p.index[c] = p.shared++;
  for (int c = 0; c < nf; ++c)  // shared columns after each part's own
    if (p.part_of_column[c] < 0) p.index[c] = -1 - p.index[c];
  return p;
}

PartitionedReducedSystem::PartitionedReducedSystem(ReducedPartition partition)
    : p_(std::move(partition)) {
  columns_.resize(p_.parts());
  for (int part = 0; part < p_.parts(); ++part) {
    m_.push_back(Eigen::MatrixXd::Zero(PartColumns(part), PartColumns(part)));
    columns_[part].resize(PartColumns(part));
  }
  const int nf = static_cast<int>(p_.index.size());
  for (int c = 0; c < nf; ++c) {
    if (p_.part_of_column[c] >= 0) {
      columns_[p_.part_of_column[c]][p_.index[c]] = c;
    } else {
      for (int part = 0; part < p_.parts(); ++part)
        columns_[part][PartIndex(part, c)] = c;
    }
  }
}

int PartitionedReducedSystem::LargestPart() const {
  int largest = 0;
  for (int part = 0; part < p_.parts(); ++part)
    largest = std::max(largest, PartColumns(part));
  return largest;
}

void PartitionedReducedSystem::SetZero() {
  for (Eigen::MatrixXd& m : m_) m.setZero();
}

void PartitionedReducedSystem::AddLower(const PartitionedReducedSystem& other) {
  for (size_t part = 0; part < m_.size(); ++part)
    m_[part].triangularView<Eigen::Lower>() += other.m_[part];
}

Eigen::VectorXd PartitionedReducedSystem::Diagonal() const {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(p_.index.size()));
  for (size_t part = 0; part < m_.size(); ++part)
    for (size_t i = 0; i < columns_[part].size(); ++i)
      d[columns_[part][i]] += m_[part](i, i);
  return d;
}

double PartitionedReducedSystem::Quadratic(const Eigen::VectorXd& x) const {
  double sum = 0.0;
  Eigen::VectorXd xc;
  for (size_t part = 0; part < m_.size(); ++part) {
    const std::vector<int>& columns = columns_[part];
    xc.resize(static_cast<Eigen::Index>(columns.size()));
    for (size_t i = 0; i < columns.size(); ++i) xc[i] = x[columns[i]];
    if (xc.size() > 0) sum += xc.dot(m_[part].selfadjointView<Eigen::Lower>() * xc);
  }
  return sum;
}

bool PartitionedReducedSystem::Solve(const Eigen::VectorXd& b, int threads,
                                     Eigen::VectorXd* y) const {
  y->resize(b.size());
  if (b.size() == 0) return true;
  if (p_.parts() == 1 && p_.shared == 0) {  // the whole S, natural order
    const Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> llt(m_[0]);
    if (llt.info() != Eigen::Success) return false;
    *y = llt.solve(b);
    return true;
  }
  // Per part: A_c^-1 b_c, X_c = A_c^-1 E_c, and what they take from the shared rows.
  const int ns = p_.shared, parts = p_.parts();
  struct alignas(64) PartSolve {  // (own cache lines: the two pieces write them)
    Eigen::VectorXd w, eb;
    Eigen::MatrixXd x, q;
    bool ok = true;
  };
  std::vector<PartSolve> solves(parts);
  ForEachFixedPiece(threads, [&](int piece) {
    const auto [from, to] = PieceRange(static_cast<size_t>(parts), piece);
    for (size_t part = from; part < to; ++part) {
      PartSolve& s = solves[part];
      const Eigen::MatrixXd& m = m_[part];
      const int own = p_.part_size[part];
      const Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> a(m.topLeftCorner(own, own));
      if (a.info() != Eigen::Success) {
        s.ok = false;
        continue;
      }
      s.w.resize(own);
      for (int i = 0; i < own; ++i) s.w[i] = b[columns_[part][i]];
      a.solveInPlace(s.w);
      if (ns == 0) continue;
      // E_c^T: the shared rows of the part's own columns (in the lower triangle).
      const auto et = m.bottomLeftCorner(ns, own);
      s.x = a.solve(et.transpose());
      s.q.noalias() = et * s.x;
      s.eb.noalias() = et * s.w;
    }
  });
  for (const PartSolve& s : solves)
    if (!s.ok) return false;
  Eigen::VectorXd ys;
  if (ns > 0) {
    Eigen::MatrixXd z = Eigen::MatrixXd::Zero(ns, ns);
    ys.resize(ns);
    for (int k = 0; k < ns; ++k) ys[k] = b[columns_[0][p_.part_size[0] + k]];
    for (int part = 0; part < parts; ++part) {
      z.triangularView<Eigen::Lower>() += m_[part].bottomRightCorner(ns, ns);
      z -= solves[part].q;
      ys -= solves[part].eb;
    }
    const Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> llt(z);
    if (llt.info() != Eigen::Success) return false;
    llt.solveInPlace(ys);
    for (int k = 0; k < ns; ++k) (*y)[columns_[0][p_.part_size[0] + k]] = ys[k];
  }
  for (int part = 0; part < parts; ++part) {
    PartSolve& s = solves[part];
    if (ns > 0) s.w.noalias() -= s.x * ys;
    for (int i = 0; i < p_.part_size[part]; ++i) (*y)[columns_[part][i]] = s.w[i];
  }
  return true;
}

int PartitionedReducedSystem::PartOf(const std::vector<int>& columns) const {
  for (int c : columns)
    if (p_.part_of_column[c] >= 0) return p_.part_of_column[c];
  return 0;
}

double& PartitionedReducedSystem::Cell(int part, int a, int b) {
  const int i = PartIndex(part, a), j = PartIndex(part, b);
  return i >= j ? m_[part](i, j) : m_[part](j, i);
}

bool PartitionedReducedSystem::Invert(double max_condition, double* condition,
                                      int* columns) {
  *condition = 0.0;
  const int ns = p_.shared;
  for (Eigen::MatrixXd& m : m_) Symmetrize(&m);
  // Z = F - sum_c Q_c, F the sum of every part's shared block.
  shared_ = Eigen::MatrixXd::Zero(ns, ns);
  std::vector<Eigen::MatrixXd> q(m_.size());
  for (size_t part = 0; part < m_.size() && ns > 0; ++part) {
    const Eigen::MatrixXd& m = m_[part];
    const int own = p_.part_size[part];
    shared_ += m.bottomRightCorner(ns, ns);
    const Eigen::LLT<Eigen::MatrixXd> a(m.topLeftCorner(own, own));
    if (a.info() != Eigen::Success) {
      *columns = own + ns;
      *condition = INFINITY;
      return false;
    }
    const Eigen::MatrixXd e = m.topRightCorner(own, ns);
    q[part] = e.transpose() * a.solve(e);
    shared_ -= q[part];
  }
  for (size_t part = 0; part < m_.size(); ++part) {
    Eigen::MatrixXd& m = m_[part];
    const int n = static_cast<int>(m.rows());
    if (n == 0) continue;
    if (ns > 0) m.bottomRightCorner(ns, ns) = shared_ + q[part];
    const Eigen::LLT<Eigen::MatrixXd> llt(m);
    const double rcond = llt.info() == Eigen::Success ? llt.rcond() : 0.0;
    const double c = rcond > 0.0 ? 1.0 / rcond : INFINITY;
    *condition = std::max(*condition, c);
    if (!(rcond > 0.0) || c > max_condition) {
      *columns = n;
      return false;
    }
    m.setIdentity();
    llt.solveInPlace(m);
  }
  return true;
}

double PartitionedReducedSystem::Inverse(int a, int b) const {
  const int pa = p_.part_of_column[a], pb = p_.part_of_column[b];
  const auto at = [&](int part, int column) { return PartIndex(part, column); };
  if (pa < 0 || pb < 0 || pa == pb) {
    const int part = pa >= 0 ? pa : (pb >= 0 ? pb : 0);
    return m_[part](at(part, a), at(part, b));
  }
  // Two parts: Sigma_ab = Sigma_a,shared Z Sigma_shared,b (zero without shared columns).
  const int ns = p_.shared;
  if (ns == 0) return 0.0;
  const Eigen::VectorXd left = m_[pa].row(at(pa, a)).tail(ns).transpose();
  const Eigen::VectorXd right = m_[pb].col(at(pb, b)).tail(ns);
  return left.dot(shared_ * right);
}

void PartitionedReducedSystem::Gather(int part, const std::vector<int>& columns,
                                      Eigen::MatrixXd* out) const {
  const int t = static_cast<int>(columns.size());
  std::vector<int> at(t);
  for (int k = 0; k < t; ++k) at[k] = PartIndex(part, columns[k]);
  out->resize(t, t);
  const Eigen::MatrixXd& m = m_[part];
  for (int a = 0; a < t; ++a)
    for (int b = 0; b < t; ++b) (*out)(a, b) = m(at[a], at[b]);
}

}  // namespace boresight
