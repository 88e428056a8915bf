// The reduced system S of a Schur covariance held by parts. In a multi-pass campaign the
// images of one pass never share a point with another pass's, so after the columns every
// point touches (theta, the focal length: the "shared" columns) S is block-diagonal:
//   S = [A_1       E_1]
//       [    ...   ...]     A_c: pass c's image columns, F: the shared columns.
//       [E_1^T ... F  ]
// Its inverse restricted to one part and the shared columns is the inverse of
//   L_c = [A_c E_c; E_c^T Z + Q_c],  Q_c = E_c^T A_c^-1 E_c,  Z = F - sum_d Q_d,
// so every entry a point's marginal covariance reads costs O(sum_c (n_c + n_s)^3) in
// all instead of O(n^3) for the whole S, and the memory is sum_c (n_c + n_s)^2 instead
// of n^2: linear in the passes (docs/performance.md, "The sparse campaign"). With one
// part (every point in every image) it is the whole S, held and inverted densely.
// The same storage holds the batched Schur step's reduced information U and its S,
// solved by the same elimination: the shared columns' Schur complement Z, then each
// part (Solve).
#ifndef BORESIGHT_BA_ESTIMATION_PARTITIONED_REDUCED_SYSTEM_H_
#define BORESIGHT_BA_ESTIMATION_PARTITIONED_REDUCED_SYSTEM_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace boresight {

// Which part each reduced column belongs to.
struct ReducedPartition {
  // Column -> part (0-based), or -1 for a shared column (in every part).
  std::vector<int> part_of_column;
  // Column -> its index in its part's matrix: the part's own columns first (ascending),
  // then the shared ones (ascending); a shared column k-th among them is stored as
  // -1 - k, its row in part c being part_size[c] + k.
  std::vector<int> index;
  std::vector<int> part_size;  // own columns of each part
  int shared = 0;              // shared columns
  int parts() const { return static_cast<int>(part_size.size()); }
};

// The partition of nf reduced columns: a column touched by more than half of the
// `points` lists is shared; the others are joined into one part whenever a point list
// or a coupling list (a residual on reduced columns only) touches both. One part, or
// none, gives the single dense part (no shared columns, natural order).
ReducedPartition PartitionReducedColumns(int nf,
                                         const std::vector<std::vector<int>>& points,
                                         const std::vector<std::vector<int>>& couplings);

class PartitionedReducedSystem {
 public:
  PartitionedReducedSystem() = default;
  explicit PartitionedReducedSystem(ReducedPartition partition);

  const ReducedPartition& partition() const { return p_; }
  // The part of a set of columns that all lie in one part or are shared (0 if all are
  // shared).
  int PartOf(const std::vector<int>& columns) const;
  int PartColumns(int part) const { return p_.part_size[part] + p_.shared; }
  // The columns of a part's matrix, in its order (its own, then the shared).
  const std::vector<int>& ColumnsOf(int part) const { return columns_[part]; }
  // The largest part's matrix size (own and shared columns).
  int LargestPart() const;
  // A column's row in the part's matrix (the part's own columns, then the shared).
  int PartIndex(int part, int column) const {
    const int i = p_.index[column];
    return i >= 0 ? i : p_.part_size[part] - 1 - i;
  }
  // The part's matrix: S over the part's own and the shared columns, only its lower
  // triangle accumulated (the shared block: the part's own contributions). Before
  // Invert.
  Eigen::MatrixXd& Matrix(int part) { return m_[part]; }
  const Eigen::MatrixXd& Matrix(int part) const { return m_[part]; }
  // S(a, b) of two columns of one part (or shared), lower triangle of the part's matrix.
  double& Cell(int part, int a, int b);

  // Every part's matrix set to zero, for a new sum.
  void SetZero();
  // Adds another system's lower triangles (the same partition) to this one's.
  void AddLower(const PartitionedReducedSystem& other);
  // diag(S) by column (a shared column's entry: the sum over the parts).
  Eigen::VectorXd Diagonal() const;
  // x^T S x for x by column, from the lower triangles.
  double Quadratic(const Eigen::VectorXd& x) const;
  // Solves S y = b (b and y by column) from the lower triangles, leaving them as they
  // were: each part's own block A_c factorised (the parts in two fixed pieces on
  // `threads` threads, summed in part order: the same bits on one thread or two), then
  // Z = F - sum_c E_c^T A_c^-1 E_c over the shared columns, then each part's columns
  // back-substituted. One part without shared columns is one Cholesky of the whole S.
  // False when an A_c or Z is not positive definite.
  bool Solve(const Eigen::VectorXd& b, int threads, Eigen::VectorXd* y) const;

  // Inverts every part (false: a part is not positive definite, or its estimated
  // condition after scaling exceeds max_condition; *columns then its size).
  // *condition: the largest estimated (L1) condition over the parts.
  bool Invert(double max_condition, double* condition, int* columns);

  // After Invert: (S^-1)(a, b) for any two columns, and the sub-matrix of S^-1 over
  // columns that lie in one part (or are shared).
  double Inverse(int a, int b) const;
  void Gather(int part, const std::vector<int>& columns, Eigen::MatrixXd* out) const;
  // S^-1 over the part's columns (the part's matrix order), for batched products.
  const Eigen::MatrixXd& PartInverse(int part) const { return m_[part]; }

 private:
  ReducedPartition p_;
  std::vector<std::vector<int>> columns_;  // per part: its matrix's columns (ColumnsOf)
  std::vector<Eigen::MatrixXd> m_;  // per part: S's lower triangle, then S^-1 there
  Eigen::MatrixXd shared_;          // after Invert: Z over the shared columns
};

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_PARTITIONED_REDUCED_SYSTEM_H_
