// `boresight eop` through the real executable: the committed finals2000A excerpt
// becomes an eop.csv that the image-set reader's ReadEopCsv takes, with the values of
// the excerpt's columns and its I/P flags; stdout names the span and the predictions.
// Refusals: tests/data/bad_cli/eop_*.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app_test_util.h"
#include "io/eop_io.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kIers = std::string(BORESIGHT_SOURCE_DIR) + "/tests/data/iers";

TEST(EopAppTest, ConvertsFinals2000AToAnEopCsvTheReaderTakes) {
  const std::string dir = MakeTempDir("eop");
  ASSERT_FALSE(dir.empty());
  const std::string out = dir + "/eop.csv";
  const CommandResult r = RunBoresight("eop --from_iers=" + kIers +
                                       "/finals2000A_prediction.txt --out=" + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out,
            out + ": 2 days, 2020-12-03 to 2020-12-04, from " + kIers +
                "/finals2000A_prediction.txt (finals2000A, Bulletin A)\n"
                "  polar motion: IERS values to 2020-12-03, predictions from "
                "2020-12-04\n"
                "  UT1-UTC: IERS values to 2020-12-03, predictions from 2020-12-04\n"
                "  1 day(s) after the last values have none (past the predictions): "
                "not written\n");
  EXPECT_EQ(ReadFile(out),
            "date,ut1_utc_s,xp_arcsec,yp_arcsec,extra_polar_motion_flag,"
            "extra_ut1_utc_flag\n"
            "2020-12-03,-0.1783084,0.104564,0.287542,I,I\n"
            "2020-12-04,-0.1778707,0.102993,0.287625,P,P\n");
  EopTable table;
  std::string error;
  ASSERT_TRUE(io::ReadEopCsv(out, &table, &error)) << error;
  ASSERT_EQ(table.rows().size(), 2u);
  EXPECT_EQ(table.rows()[1].mjd, 59187.0);
  EXPECT_EQ(table.rows()[1].ut1_utc_s, -0.1778707);
  // An existing --out is refused before any work, and left as it was.
  const CommandResult again = RunBoresight("eop --from_iers=" + kIers +
                                           "/finals2000A_leap_2017.txt --out=" + out);
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_EQ(ReadFile(out).size(), 166u);
  fs::remove_all(dir);
}

TEST(EopAppTest, ConvertsEopC04WithoutFlags) {
  const std::string dir = MakeTempDir("eop_c04");
  ASSERT_FALSE(dir.empty());
  const std::string out = dir + "/eop.csv";
  const CommandResult r = RunBoresight("eop --iers_format=c04 --from_iers=" + kIers +
                                       "/eopc04_14_leap_2017.txt --out=" + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, out + ": 4 days, 2017-01-01 to 2017-01-04, from " + kIers +
                       "/eopc04_14_leap_2017.txt (EOP 14 C04, final values; 1 header "
                       "line(s) skipped)\n");
  EopTable table;
  std::string error;
  ASSERT_TRUE(io::ReadEopCsv(out, &table, &error)) << error;
  ASSERT_EQ(table.rows().size(), 4u);
  // "2017   1   1  57754   0.080406   0.263110   0.5912977 ..."
  EXPECT_EQ(table.rows()[0].mjd, 57754.0);
  EXPECT_EQ(table.rows()[0].xp_arcsec, 0.080406);
  EXPECT_EQ(table.rows()[0].yp_arcsec, 0.263110);
  EXPECT_EQ(table.rows()[0].ut1_utc_s, 0.5912977);
  EXPECT_EQ(ReadFile(out).substr(0, ReadFile(out).find('\n')),
            "date,ut1_utc_s,xp_arcsec,yp_arcsec");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace boresight::testing
