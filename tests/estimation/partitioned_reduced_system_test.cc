// The reduced system held by parts (partitioned_reduced_system.h) against the dense
// matrix it stands for: a random positive definite S with three parts' blocks and two
// shared columns, the shared columns interleaved with the parts' in the natural order
// (as theta comes before the images), the shared block split over the parts as the
// batched step accumulates it. Solve, Diagonal and Quadratic against Eigen's dense LDLT
// and products; the same bits on one thread and two; the partition's rules.
#include "ba/estimation/partitioned_reduced_system.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>

namespace boresight {
namespace {

// Columns 0 and 7 shared; parts {1, 2, 3}, {4, 5, 6, 8}, {9, 10}.
constexpr int kColumns = 11;
const std::vector<std::vector<int>> kPartColumns = {{1, 2, 3}, {4, 5, 6, 8}, {9, 10}};
const std::vector<int> kShared = {0, 7};

// Point lists that give that partition: every point on both shared columns, each on
// columns of one part.
std::vector<std::vector<int>> PointLists() {
  std::vector<std::vector<int>> points;
  for (const std::vector<int>& part : kPartColumns)
    for (int repeat = 0; repeat < 2; ++repeat) {
      std::vector<int> list = kShared;
      list.insert(list.end(), part.begin(), part.end());
      std::sort(list.begin(), list.end());
      points.push_back(list);
    }
  return points;
}

// A random positive definite S with zeros between different parts' columns.
Eigen::MatrixXd ArrowMatrix(const ReducedPartition& p, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd g(kColumns, 3 * kColumns);
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j) g(i, j) = n(rng);
  Eigen::MatrixXd s = g * g.transpose() / g.cols();
  for (int a = 0; a < kColumns; ++a)
    for (int b = 0; b < kColumns; ++b) {
      const int pa = p.part_of_column[a], pb = p.part_of_column[b];
      if (pa >= 0 && pb >= 0 && pa != pb) s(a, b) = 0.0;
    }
  s.diagonal().array() += 1.0;  // positive definite after the zeros
  return s;
}

// s's lower triangle into the parts; a shared-shared entry split over every part.
void Fill(const Eigen::MatrixXd& s, PartitionedReducedSystem* system) {
  const ReducedPartition& p = system->partition();
  for (int a = 0; a < kColumns; ++a)
    for (int b = 0; b <= a; ++b) {
      const int pa = p.part_of_column[a], pb = p.part_of_column[b];
      if (pa >= 0 && pb >= 0 && pa != pb) continue;
      if (pa < 0 && pb < 0) {
        for (int part = 0; part < p.parts(); ++part)
          system->Cell(part, a, b) += s(a, b) / p.parts();
      } else {
        system->Cell(pa >= 0 ? pa : pb, a, b) = s(a, b);
      }
    }
}

TEST(PartitionedReducedSystemTest, PartitionSharesTheColumnsEveryPointTouches) {
  const ReducedPartition p = PartitionReducedColumns(kColumns, PointLists(), {});
  ASSERT_EQ(p.parts(), 3);
  EXPECT_EQ(p.shared, 2);
  for (int c : kShared) EXPECT_EQ(p.part_of_column[c], -1) << c;
  for (size_t part = 0; part < kPartColumns.size(); ++part)
    for (int c : kPartColumns[part]) EXPECT_EQ(p.part_of_column[c], part) << c;
  PartitionedReducedSystem system(p);
  EXPECT_EQ(system.ColumnsOf(1), (std::vector<int>{4, 5, 6, 8, 0, 7}));
  EXPECT_EQ(system.LargestPart(), 6);
  // A residual on columns 3 and 9 (parts 0 and 2) joins those two parts.
  const ReducedPartition joined =
      PartitionReducedColumns(kColumns, PointLists(), {{3, 9}});
  EXPECT_EQ(joined.parts(), 2);
  EXPECT_EQ(joined.part_of_column[1], joined.part_of_column[10]);
}

TEST(PartitionedReducedSystemTest, SolveDiagonalAndQuadraticMatchTheDenseMatrix) {
  PartitionedReducedSystem system(PartitionReducedColumns(kColumns, PointLists(), {}));
  const Eigen::MatrixXd s = ArrowMatrix(system.partition(), 5);
  Fill(s, &system);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd b(kColumns);
  for (int i = 0; i < kColumns; ++i) b[i] = n(rng);
  const Eigen::VectorXd expected = s.ldlt().solve(b);
  Eigen::VectorXd y, y2;
  ASSERT_TRUE(system.Solve(b, 1, &y));
  // The condition of s is below 1e2: 1e-13 is a hundred ulps of the solution.
  EXPECT_LE((y - expected).norm(), 1e-13 * expected.norm());
  ASSERT_TRUE(system.Solve(b, 2, &y2));
  EXPECT_EQ(y, y2);  // the parts' sums in part order on one thread or two
  Eigen::VectorXd again;
  ASSERT_TRUE(system.Solve(b, 1, &again));  // the matrices are left as they were
  EXPECT_EQ(again, y);
  EXPECT_LE((system.Diagonal() - s.diagonal()).norm(), 1e-14 * s.diagonal().norm());
  const double quadratic = b.dot(s * b);
  EXPECT_NEAR(system.Quadratic(b), quadratic, 1e-13 * std::abs(quadratic));

  // AddLower: twice the system solves to half the step.
  PartitionedReducedSystem twice = system;
  twice.AddLower(system);
  Eigen::VectorXd half;
  ASSERT_TRUE(twice.Solve(b, 1, &half));
  EXPECT_LE((2.0 * half - expected).norm(), 1e-13 * expected.norm());
  twice.SetZero();
  EXPECT_EQ(twice.Diagonal(), Eigen::VectorXd::Zero(kColumns));
}

TEST(PartitionedReducedSystemTest, PartsWithoutSharedColumnsAndOneDensePart) {
  // No shared column (no point touches more than half): three independent blocks.
  std::vector<std::vector<int>> points;
  for (const std::vector<int>& part : kPartColumns) points.push_back(part);
  PartitionedReducedSystem blocks(
      PartitionReducedColumns(kColumns, points, {{0, 1}, {7, 4}}));
  ASSERT_EQ(blocks.partition().parts(), 3);
  ASSERT_EQ(blocks.partition().shared, 0);
  // One point on every column: one dense part in natural order.
  std::vector<int> all(kColumns);
  for (int c = 0; c < kColumns; ++c) all[c] = c;
  PartitionedReducedSystem dense(PartitionReducedColumns(kColumns, {all}, {}));
  ASSERT_EQ(dense.partition().parts(), 1);
  EXPECT_EQ(dense.ColumnsOf(0), all);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(kColumns, -1.0, 2.0);
  for (PartitionedReducedSystem* system : {&blocks, &dense}) {
    const Eigen::MatrixXd s = ArrowMatrix(system->partition(), 6);
    for (int a = 0; a < kColumns; ++a)
      for (int c = 0; c <= a; ++c) {
        const int pa = system->partition().part_of_column[a];
        if (pa == system->partition().part_of_column[c]) system->Cell(pa, a, c) = s(a, c);
      }
    const Eigen::VectorXd expected = s.ldlt().solve(b);
    Eigen::VectorXd y;
    ASSERT_TRUE(system->Solve(b, 2, &y));
    EXPECT_LE((y - expected).norm(), 1e-13 * expected.norm());
  }
}

TEST(PartitionedReducedSystemTest, SolveRefusesAPartOrASharedBlockNotPositiveDefinite) {
  PartitionedReducedSystem system(PartitionReducedColumns(kColumns, PointLists(), {}));
  const Eigen::MatrixXd s = ArrowMatrix(system.partition(), 7);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(kColumns);
  Eigen::VectorXd y;
  PartitionedReducedSystem part_broken = system;
  Fill(s, &part_broken);
  part_broken.Cell(2, 9, 9) = -1.0;  // part 2's own block
  EXPECT_FALSE(part_broken.Solve(b, 1, &y));
  // Z = F - sum_c Q_c: a shared diagonal taken below what the parts' blocks need.
  PartitionedReducedSystem shared_broken = system;
  Fill(s, &shared_broken);
  for (int part = 0; part < 3; ++part) shared_broken.Cell(part, 7, 7) = 0.0;
  EXPECT_FALSE(shared_broken.Solve(b, 1, &y));
}

}  // namespace
}  // namespace boresight
