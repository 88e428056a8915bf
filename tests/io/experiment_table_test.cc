// table.md's row settings and its consistency section on a report built by hand:
// each row states its rows-file flags; Ceres' reported sd / MC sd gets a column only
// where it differs from the Ceres efficiency as printed; the verdict words follow the
// row's flags (yes / **no** / not resolved).
#include <gtest/gtest.h>

#include <string>

#include "io/experiment_io.h"

namespace boresight::io {
namespace {

// Two rows with a bound: MC sd 1e-5 everywhere, bound `crlb`, reported `reported`.
ExperimentReport Report(double crlb, double reported, bool beyond = true) {
  ExperimentReport r;
  r.title = "table_x";
  r.error_source = "all";
  r.runs = 100;
  r.row_names = {"A", "B"};
  r.n_l = {1, 60};
  r.row_flags = {"--pointing_error_m=0 --resolution_m=1", ""};
  r.paper = {std::nullopt, std::nullopt};
  for (int k = 0; k < 2; ++k) {
    RowSummary s;
    s.n = 100;
    s.fuzzy.sd_rad = s.iterated.sd_rad = s.ceres.sd_rad = Eigen::Vector3d::Constant(1e-5);
    s.has_crlb = true;
    s.crlb_sd_rad = Eigen::Vector3d::Constant(crlb);
    s.efficiency_fuzzy = s.efficiency_iterated = s.efficiency_ceres =
        s.crlb_sd_rad / 1e-5;
    s.n_nees = 100;
    s.ceres_reported_sd_rad = Eigen::Vector3d::Constant(reported);
    s.nees_mean = 3.0;
    s.nees_lo = 2.5;
    s.nees_hi = 3.5;
    s.nees_consistent = true;
    r.summaries.push_back(s);
  }
  r.summaries[1].flagged = true;
  r.summaries[1].beyond_sampling = beyond;
  r.summaries[1].reason = "t2 1.20: outside";
  return r;
}

TEST(ExperimentTableTest, SettingsAndNoColumnThatRepeatsAnother) {
  const std::string same = MarkdownTable(Report(1e-5, 1e-5));
  EXPECT_NE(same.find("| A | `--pointing_error_m=0` `--resolution_m=1` | 1 |"),
            std::string::npos)
      << same;
  EXPECT_NE(same.find("| B | the flagfile's | 60 |"), std::string::npos) << same;
  EXPECT_EQ(same.find("| Ceres reported sd / MC sd |"), std::string::npos) << same;
  EXPECT_NE(same.find("is not a column of its own"), std::string::npos) << same;
  EXPECT_NE(
      same.find("| A | 1.00 / 1.00 / 1.00 | 1.00 / 1.00 / 1.00 | 1.00 / 1.00 / 1.00 | "
                "3.00 [2.50, 3.50] | yes |"),
      std::string::npos)
      << same;
  EXPECT_NE(same.find("| **no**: t2 1.20: outside |"), std::string::npos) << same;

  // Reported 10 % above the bound: 1.10 against an efficiency of 1.00, a column of its
  // own.
  const std::string differs = MarkdownTable(Report(1e-5, 1.1e-5));
  EXPECT_NE(differs.find("| Ceres reported sd / MC sd |"), std::string::npos) << differs;
  EXPECT_NE(differs.find("| 1.10 / 1.10 / 1.10 | 3.00 [2.50, 3.50] | yes |"),
            std::string::npos)
      << differs;
  EXPECT_EQ(differs.find("is not a column of its own"), std::string::npos) << differs;

  // Flagged, every named axis inside its sampling interval: not resolved, not "no".
  const std::string unresolved = MarkdownTable(Report(1e-5, 1e-5, false));
  EXPECT_NE(unresolved.find("| not resolved: t2 1.20: outside |"), std::string::npos)
      << unresolved;
  EXPECT_EQ(unresolved.find("**no**"), unresolved.find("**no** when")) << unresolved;
}

}  // namespace
}  // namespace boresight::io
