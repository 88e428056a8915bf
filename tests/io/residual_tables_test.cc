// The residual tables against a case computed by hand: two images, two points, four
// observations, one of them rejected.
//   obs  image point  res (col, row)  |res|
//   0    I1    P1     ( 3,  4)        5
//   1    I1    P2     ( 0, -2)        2
//   2    I2    P1     ( 1,  1)        rejected
//   3    I2    P2     (-6,  8)        10
// I1: RMS col sqrt(9/2), row sqrt(20/2), max 5; I2: 1 used, 1 rejected, 6, 8, 10;
// P1: 1 used, 1 rejected, 3, 4, 5; P2: sqrt(36/2), sqrt(68/2), 10;
// all: 3 used, 1 rejected, sqrt(45/3), sqrt(84/3), 10.
#include "io/residual_tables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace boresight::io {
namespace {

ImageSet Set() {
  ImageSet set;
  for (const char* id : {"I1", "I2"}) {
    Image i;
    i.id = id;
    set.images.push_back(i);
  }
  for (const char* id : {"P1", "P2"}) {
    Point p;
    p.id = id;
    set.points.push_back(p);
  }
  for (auto [image, point] : {std::pair{0, 0}, {0, 1}, {1, 0}, {1, 1}}) {
    Observation o;
    o.image = image;
    o.point = point;
    set.observations.push_back(o);
  }
  return set;
}

std::vector<ObservationResidual> Residuals() {
  const double res[4][2] = {{3, 4}, {0, -2}, {1, 1}, {-6, 8}};
  std::vector<ObservationResidual> out;
  for (int k = 0; k < 4; ++k) {
    ObservationResidual r;
    r.observation = k;
    r.res_col_px = res[k][0];
    r.res_row_px = res[k][1];
    r.outlier = k == 2;
    out.push_back(r);
  }
  return out;
}

void Expect(const ResidualSummary& s, int used, int rejected, double col, double row,
            double max) {
  EXPECT_EQ(s.used, used);
  EXPECT_EQ(s.rejected, rejected);
  EXPECT_NEAR(s.rms_col_px, col, 1e-12);
  EXPECT_NEAR(s.rms_row_px, row, 1e-12);
  EXPECT_NEAR(s.max_abs_px, max, 1e-12);
}

TEST(ResidualTablesTest, PerImagePerPointAndTotalByHand) {
  const ImageSet set = Set();
  const std::vector<ObservationResidual> r = Residuals();
  const auto images = SummariseResiduals(set, r, ResidualGrouping::kImage);
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[0].index, 0);
  Expect(images[0], 2, 0, std::sqrt(4.5), std::sqrt(10.0), 5.0);
  Expect(images[1], 1, 1, 6.0, 8.0, 10.0);
  const auto points = SummariseResiduals(set, r, ResidualGrouping::kPoint);
  ASSERT_EQ(points.size(), 2u);
  Expect(points[0], 1, 1, 3.0, 4.0, 5.0);
  Expect(points[1], 2, 0, std::sqrt(18.0), std::sqrt(34.0), 10.0);
  Expect(TotalResiduals(r), 3, 1, std::sqrt(15.0), std::sqrt(28.0), 10.0);
}

TEST(ResidualTablesTest, MarkdownRowsWithAndWithoutBefore) {
  const ImageSet set = Set();
  const std::vector<ObservationResidual> r = Residuals();
  const std::string after =
      ResidualTableMarkdown(set, r, nullptr, ResidualGrouping::kImage);
  EXPECT_NE(after.find("\n| I2 | 1 | 1 | 6.0000 | 8.0000 | 10.0000 |\n"),
            std::string::npos)
      << after;
  EXPECT_NE(after.find("\n| **all** | 3 | 1 | 3.8730 | 5.2915 | 10.0000 |\n"),
            std::string::npos)
      << after;
  // Before: only I1's first observation, so I2 has no residual before.
  const std::vector<ObservationResidual> before = {r[0]};
  const std::string both =
      ResidualTableMarkdown(set, r, &before, ResidualGrouping::kImage);
  EXPECT_NE(both.find("\n| I1 | 2 | 0 | 2.1213 | 3.1623 | 5.0000 | 1 | 0 | 3.0000 | "
                      "4.0000 | 5.0000 |\n"),
            std::string::npos)
      << both;
  EXPECT_NE(
      both.find("\n| I2 | 1 | 1 | 6.0000 | 8.0000 | 10.0000 | - | - | - | - | - |\n"),
      std::string::npos)
      << both;
  // Every line has the header's 11 cells: 12 pipes, escaped ones aside.
  std::istringstream in(both);
  for (std::string line; std::getline(in, line);) {
    int pipes = 0;
    for (size_t i = 0; i < line.size(); ++i)
      if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++pipes;
    EXPECT_EQ(pipes, 12) << line;
  }
}

}  // namespace
}  // namespace boresight::io
