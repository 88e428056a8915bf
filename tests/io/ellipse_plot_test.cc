// The file names and gnuplot strings of the error-ellipse plots: one PNG per row and
// solver whatever the row is called, and titles that cannot leave their string.
#include "io/ellipse_plot.h"

#include <gtest/gtest.h>

#include "io/gnuplot_runner.h"

namespace boresight::io {
namespace {

std::string Png(const std::string& row, const std::string& solver) {
  ObjectEllipses set;
  set.row = row;
  set.solver = solver;
  return EllipsePngName(set);
}

TEST(EllipsePlotTest, PngNamesAreOneToOneInTheRowName) {
  EXPECT_EQ(Png("60A-p1200", "multi"), "ellipses_60A-p1200_multi.png");
  EXPECT_NE(Png("a.b", "multi"), Png("a_b", "multi"));
  EXPECT_NE(Png("a b", "multi"), Png("a/b", "multi"));
  EXPECT_EQ(Png("a/b", "single_ceres"), "ellipses_a_2Fb_single_ceres.png");
}

TEST(EllipsePlotTest, GnuplotStringsKeepQuotesAndControlCharactersInside) {
  EXPECT_EQ(GnuplotString("O'Brien"), "'O''Brien'");
  EXPECT_EQ(GnuplotString("a\nset output `x`"), "'a?set output `x`'");
}

}  // namespace
}  // namespace boresight::io
