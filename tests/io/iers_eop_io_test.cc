// finals2000A through ReadIersFinals2000A: the real rows of tests/data/iers/ (values as
// their columns print them), eop.csv written from them and read back by ReadEopCsv
// exactly, the I/P flags and the dated rows past the predictions; and each malformed
// line refused by file, line and columns.
#include "io/iers_eop_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/eop_io.h"
#include "io/text_file.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {
using testing::DataDir;
using testing::ReadWholeFile;
using testing::ScratchDir;
using testing::WriteWholeFile;

const std::string kLeap = DataDir() + "/iers/finals2000A_leap_2017.txt";
const std::string kPrediction = DataDir() + "/iers/finals2000A_prediction.txt";
const std::string kC04 = DataDir() + "/iers/eopc04_14_leap_2017.txt";

TEST(IersEopTest, ReadsTheBulletinAColumnsOfRealRows) {
  IersEopSeries series;
  std::string error;
  ASSERT_TRUE(ReadIersFinals2000A(kLeap, &series, &error)) << error;
  ASSERT_EQ(series.days.size(), 5u);
  EXPECT_EQ(series.trailing_days_without_values, 0);
  // "161231 57753.00 I  0.081400 0.000052  0.263094 0.000039  I-0.4077601 ..."
  const IersEopDay& d = series.days[2];
  EXPECT_EQ(d.eop.date, "2016-12-31");
  EXPECT_EQ(d.eop.mjd, 57753.0);
  EXPECT_EQ(d.eop.xp_arcsec, 0.081400);
  EXPECT_EQ(d.eop.yp_arcsec, 0.263094);
  EXPECT_EQ(d.eop.ut1_utc_s, -0.4077601);
  EXPECT_EQ(d.polar_motion_flag, 'I');
  EXPECT_EQ(d.ut1_utc_flag, 'I');
  EXPECT_EQ(d.line, 3);
  // "17 1 1 57754.00 ...": the blank-padded month and day of the two-digit fields.
  EXPECT_EQ(series.days[3].eop.date, "2017-01-01");
  EXPECT_EQ(series.days[3].eop.ut1_utc_s, 0.5912821);
}

TEST(IersEopTest, EopCsvOfTheRowsReadsBackExactly) {
  IersEopSeries series;
  std::string error;
  ASSERT_TRUE(ReadIersFinals2000A(kLeap, &series, &error)) << error;
  std::vector<EopRow> rows;
  std::vector<std::string> flags;
  for (const IersEopDay& d : series.days) {
    rows.push_back(d.eop);
    flags.push_back(std::string(1, d.ut1_utc_flag));
  }
  std::string text;
  ASSERT_TRUE(EopCsvText(EopTable(rows), {{"extra_ut1_utc_flag", flags}}, "eop.csv",
                         &text, &error))
      << error;
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "date,ut1_utc_s,xp_arcsec,yp_arcsec,extra_ut1_utc_flag");
  ScratchDir scratch("iers_eop");
  const std::string path = scratch.path() + "/eop.csv";
  ASSERT_TRUE(WriteTextFile(path, text, &error)) << error;
  EopTable back;
  ASSERT_TRUE(ReadEopCsv(path, &back, &error)) << error;
  ASSERT_EQ(back.rows().size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back.rows()[i].date, rows[i].date);
    EXPECT_EQ(back.rows()[i].mjd, rows[i].mjd);
    EXPECT_EQ(back.rows()[i].ut1_utc_s, rows[i].ut1_utc_s);
    EXPECT_EQ(back.rows()[i].xp_arcsec, rows[i].xp_arcsec);
    EXPECT_EQ(back.rows()[i].yp_arcsec, rows[i].yp_arcsec);
  }
}

TEST(IersEopTest, KeepsFlagsAndSkipsTheDatedRowsPastThePredictions) {
  IersEopSeries series;
  std::string error;
  ASSERT_TRUE(ReadIersFinals2000A(kPrediction, &series, &error)) << error;
  ASSERT_EQ(series.days.size(), 2u);
  EXPECT_EQ(series.days[0].polar_motion_flag, 'I');
  EXPECT_EQ(series.days[1].polar_motion_flag, 'P');
  EXPECT_EQ(series.days[1].ut1_utc_flag, 'P');
  // "2012 4 59187.00 P  0.102993 ..." is 2020-12-04; its line ends after column 78.
  EXPECT_EQ(series.days[1].eop.date, "2020-12-04");
  EXPECT_EQ(series.days[1].eop.ut1_utc_s, -0.1778707);
  EXPECT_EQ(series.trailing_days_without_values, 1);
}

// The message for `lines` written as a file (the good rows of kLeap with one changed).
std::string ErrorOf(const std::string& content) {
  ScratchDir scratch("iers_bad");
  const std::string path = scratch.path() + "/finals.txt";
  WriteWholeFile(path, content);
  IersEopSeries series;
  std::string error;
  EXPECT_FALSE(ReadIersFinals2000A(path, &series, &error));
  const size_t at = error.find("finals.txt");
  return at == std::string::npos ? error : error.substr(at);
}

// `line` with `text` written over it from index `at` (same length; a helper instead of
// std::string::replace, which GCC 12 flags with a false -Wrestrict).
std::string Over(const std::string& line, size_t at, const std::string& text) {
  return line.substr(0, at) + text + line.substr(at + text.size());
}

TEST(IersEopTest, RefusesMalformedLinesByLineAndColumns) {
  const std::string good = ReadWholeFile(kLeap);
  const std::string line1 = good.substr(0, good.find('\n') + 1);
  const std::string line2 =
      good.substr(line1.size(), good.find('\n', line1.size()) + 1 - line1.size());
  EXPECT_EQ(
      ErrorOf(line1 + line2.substr(0, 60) + "\n"),
      "finals.txt:2: expected a finals2000A line of at least 68 characters (UT1-UTC "
      "in columns 59-68), found 60 characters");
  std::string bad = Over(line2, 21, "x");  // "0.082883" -> "0.x82883"
  EXPECT_EQ(ErrorOf(line1 + bad),
            "finals.txt:2: columns 19-27 (Bulletin A PM-x, arcsec): expected a number, "
            "found ' 0.x82883'");
  EXPECT_EQ(ErrorOf(line2 + line1),
            "finals.txt:2: columns 8-15 (MJD): expected an MJD after 57752 (line 1; one "
            "line per day, in order), found 57751");
  bad = Over(line2, 16, "F");
  EXPECT_EQ(ErrorOf(bad),
            "finals.txt:1: column 17 (polar-motion flag): expected I (IERS "
            "value) or P (prediction), found 'F'");
  bad = Over(line2, 4, "31");  // 161231 on the line of MJD 57752
  EXPECT_EQ(ErrorOf(bad),
            "finals.txt:1: expected columns 1-6 to be the date of MJD 57752 "
            "(161230), found '161231'");
  bad = Over(line2, 13, "50");
  EXPECT_EQ(ErrorOf(bad),
            "finals.txt:1: columns 8-15 (MJD): expected a whole day (values at 0h UTC), "
            "found 57752.5");
  bad = Over(line2, 58, "-406.91800");  // UT1-UTC in ms
  EXPECT_EQ(ErrorOf(bad),
            "finals.txt:1: columns 59-68 (Bulletin A UT1-UTC, s): expected a "
            "value within +-0.9 s (leap seconds keep it so), found -406.918");
  EXPECT_EQ(
      ErrorOf("161229 57751.00\n" + line2),
      "finals.txt:1: expected polar motion and UT1-UTC (columns 17-68), found blanks "
      "before line 2 with values (only the days after the predictions may have "
      "none)");
  EXPECT_EQ(ErrorOf("\n\n"),
            "finals.txt: expected finals2000A lines with polar motion and UT1-UTC, found "
            "none");
  EXPECT_EQ(ErrorOf("16123"),
            "finals.txt:1: expected a finals2000A line of at least 15 "
            "characters (YYMMDD MJD), found 5 characters");
}

TEST(IersEopTest, ReadsEopC04AfterItsHeader) {
  IersEopSeries series;
  std::string error;
  ASSERT_TRUE(ReadIersC04(kC04, &series, &error)) << error;
  EXPECT_EQ(series.header_lines, 1);
  ASSERT_EQ(series.days.size(), 4u);
  // "2017   1   4  57757   0.080085   0.264248   0.5875560 ..." on line 5.
  const IersEopDay& d = series.days[3];
  EXPECT_EQ(d.eop.date, "2017-01-04");
  EXPECT_EQ(d.eop.mjd, 57757.0);
  EXPECT_EQ(d.eop.xp_arcsec, 0.080085);
  EXPECT_EQ(d.eop.yp_arcsec, 0.264248);
  EXPECT_EQ(d.eop.ut1_utc_s, 0.5875560);
  EXPECT_EQ(d.line, 5);
  EXPECT_EQ(d.polar_motion_flag, 0);
}

// docs/flight-data.md: Bulletin A and C04 on 2017-01-01 differ by 0.098 and 0.035 mas
// of pole and 15.6 us of UT1-UTC (0.23 mas of Earth rotation at 15.04 arcsec per s).
TEST(IersEopTest, FinalsAndC04AgreeOnTheFirstDayOf2017) {
  IersEopSeries a, c;
  std::string error;
  ASSERT_TRUE(ReadIersFinals2000A(kLeap, &a, &error)) << error;
  ASSERT_TRUE(ReadIersC04(kC04, &c, &error)) << error;
  const EopRow& fa = a.days[3].eop;
  const EopRow& fc = c.days[0].eop;
  ASSERT_EQ(fa.date, "2017-01-01");
  ASSERT_EQ(fc.date, "2017-01-01");
  EXPECT_NEAR(std::abs(fa.xp_arcsec - fc.xp_arcsec), 0.098e-3, 1e-9);
  EXPECT_NEAR(std::abs(fa.yp_arcsec - fc.yp_arcsec), 0.035e-3, 1e-9);
  EXPECT_NEAR(std::abs(fa.ut1_utc_s - fc.ut1_utc_s), 15.6e-6, 1e-12);
  EXPECT_LT(std::abs(fa.ut1_utc_s - fc.ut1_utc_s) * 15.041 * 1e3, 0.25);  // mas
}

std::string C04ErrorOf(const std::string& content) {
  ScratchDir scratch("c04_bad");
  const std::string path = scratch.path() + "/c04.txt";
  WriteWholeFile(path, content);
  IersEopSeries series;
  std::string error;
  EXPECT_FALSE(ReadIersC04(path, &series, &error));
  const size_t at = error.find("c04.txt");
  return at == std::string::npos ? error : error.substr(at);
}

TEST(IersEopTest, RefusesMalformedC04Lines) {
  const std::string good = ReadWholeFile(kC04);
  const size_t l2 = good.find('\n') + 1, l3 = good.find('\n', l2) + 1;
  const std::string day1 = good.substr(l2, l3 - l2);
  const std::string day2 = good.substr(l3, good.find('\n', l3) + 1 - l3);
  EXPECT_EQ(C04ErrorOf(day1 + day2.substr(0, 45) + "\n"),
            "c04.txt:2: expected an EOP C04 line of at least 53 characters (UT1-UTC in "
            "columns 42-53), found 45 characters");
  EXPECT_EQ(C04ErrorOf(Over(day1, 18, "5")),
            "c04.txt:1: expected columns 1-12 to be the date of MJD 57755, found '2017   "
            "1   1'");
  EXPECT_EQ(C04ErrorOf(day2 + day1),
            "c04.txt:2: columns 13-19 (MJD): expected an MJD after 57755 (line 1; one "
            "line per day, in order), found 57754");
  EXPECT_EQ(C04ErrorOf(day1 + "a footer line\n"),
            "c04.txt:2: expected an EOP C04 line of at least 53 characters (UT1-UTC in "
            "columns 42-53), found 13 characters");
  EXPECT_EQ(C04ErrorOf(Over(day1, 26, "x")),
            "c04.txt:1: columns 20-30 (x pole, arcsec): expected a number, found '   "
            "0.08x406'");
  EXPECT_EQ(
      C04ErrorOf("header only\n"),
      "c04.txt: expected EOP C04 lines (YYYY MM DD MJD x y UT1-UTC ...), found none");
}

}  // namespace
}  // namespace boresight::io
