// The strict CSV layer: line endings, comments, header mapping, number rules and the
// text checks, on small files written by the test.
#include "io/csv_table.h"

#include <gtest/gtest.h>

#include "io/number_format.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {
using testing::ScratchDir;
using testing::WriteWholeFile;

const CsvSchema kSchema{"t.csv", {"id", "a"}, {"b"}};

TEST(CsvTableTest, HandlesCrlfBomCommentsBlankLinesAndColumnOrder) {
  ScratchDir scratch("crlf");
  const std::string path = scratch.path() + "/t.csv";
  WriteWholeFile(path, "\xEF\xBB\xBF# comment\r\n\r\n  \r\nextra_x,a,id\r\n9,+1.5,p\r\n"
                       "# another\r\n,2e-3,q");
  CsvTable t;
  std::string error;
  ASSERT_TRUE(t.Read(path, kSchema, &error)) << error;
  EXPECT_EQ(t.header_line(), 4);
  EXPECT_FALSE(t.Has("b"));
  ASSERT_EQ(t.rows().size(), 2u);
  EXPECT_EQ(t.rows()[0].line(), 5);
  EXPECT_EQ(t.rows()[1].line(), 7);
  double a = 0;
  ASSERT_TRUE(t.rows()[0].Number("a", NumberRule::kPositive, &a, &error)) << error;
  EXPECT_EQ(a, 1.5);
  ASSERT_TRUE(t.rows()[1].Number("a", NumberRule::kPositive, &a, &error)) << error;
  EXPECT_EQ(a, 2e-3);
  EXPECT_EQ(t.rows()[1].Text("id"), "q");
  EXPECT_EQ(t.rows()[1].Text("b"), "");  // absent optional column reads as empty
}

TEST(CsvTableTest, NumberRules) {
  ScratchDir scratch("numbers");
  const std::string path = scratch.path() + "/t.csv";
  WriteWholeFile(path,
                 "id,a\n"
                 "1,0\n2,-0.5\n3,1e-400\n4,-nan\n5,0x10\n6,1.\n7,.25\n8,+-1\n9,5e\n");
  CsvTable t;
  std::string error;
  ASSERT_TRUE(t.Read(path, kSchema, &error)) << error;
  const auto& r = t.rows();
  double v = 0;
  EXPECT_TRUE(r[0].Number("a", NumberRule::kNonNegative, &v, &error));
  EXPECT_FALSE(r[0].Number("a", NumberRule::kPositive, &v, &error));
  EXPECT_EQ(error, path + ":2: column a: expected a number > 0, found '0'");
  EXPECT_FALSE(r[1].Number("a", NumberRule::kNonNegative, &v, &error));
  EXPECT_EQ(error, path + ":3: column a: expected a number >= 0, found '-0.5'");
  EXPECT_FALSE(r[2].Number("a", NumberRule::kAny, &v, &error));
  EXPECT_EQ(error, path + ":4: column a: expected a number within double range, found "
                          "'1e-400'");
  EXPECT_FALSE(r[3].Number("a", NumberRule::kAny, &v, &error));
  EXPECT_EQ(error, path + ":5: column a: expected a finite number, found '-nan'");
  EXPECT_FALSE(r[4].Number("a", NumberRule::kAny, &v, &error));  // no hex
  EXPECT_TRUE(r[5].Number("a", NumberRule::kAny, &v, &error));
  EXPECT_EQ(v, 1.0);
  EXPECT_TRUE(r[6].Number("a", NumberRule::kAny, &v, &error));
  EXPECT_EQ(v, 0.25);
  EXPECT_FALSE(r[7].Number("a", NumberRule::kAny, &v, &error));
  EXPECT_FALSE(r[8].Number("a", NumberRule::kAny, &v, &error));
  int n = 0;
  EXPECT_FALSE(r[0].PositiveInt("a", &n, &error));
  EXPECT_EQ(error, path + ":2: column a: expected an integer > 0, found '0'");
}

TEST(CsvTableTest, CorrectlyRoundedNumbers) {
  // 2^-1074 * odd halfway cases and long inputs are where hand-written parsers fail.
  ScratchDir scratch("rounding");
  const std::string path = scratch.path() + "/t.csv";
  WriteWholeFile(path, "id,a\n1,9007199254740993\n2,2.2250738585072011e-308\n"
                       "3,0.1000000000000000055511151231257827021181583404541015625\n");
  CsvTable t;
  std::string error;
  ASSERT_TRUE(t.Read(path, kSchema, &error)) << error;
  double v = 0;
  ASSERT_TRUE(t.rows()[0].Number("a", NumberRule::kAny, &v, &error));
  EXPECT_EQ(v, 9007199254740992.0);  // ties to even
  ASSERT_TRUE(t.rows()[1].Number("a", NumberRule::kAny, &v, &error));
  EXPECT_EQ(v, 2.2250738585072011e-308);
  ASSERT_TRUE(t.rows()[2].Number("a", NumberRule::kAny, &v, &error));
  EXPECT_EQ(v, 0.1);
}

TEST(CsvTableTest, RejectsEmptyHeaderFields) {
  ScratchDir scratch("trailing");
  const std::string path = scratch.path() + "/t.csv";
  WriteWholeFile(path, "id,a,\n1,2,\n");
  CsvTable t;
  std::string error;
  EXPECT_FALSE(t.Read(path, kSchema, &error));
  EXPECT_EQ(error, path + ":1: expected a column name in header field 3, found an empty field");
}

TEST(CsvTableTest, TextChecks) {
  std::string why;
  EXPECT_TRUE(CheckText("Ω-marker ünïcödé 🛰", &why));
  EXPECT_FALSE(CheckText("\xC0\xAF", &why));  // overlong '/'
  EXPECT_EQ(why, "expected UTF-8 text, found byte 0xC0 at offset 0");
  EXPECT_FALSE(CheckText("a\xED\xA0\x80", &why));  // a surrogate
  EXPECT_FALSE(CheckText("\xE2\x82", &why));        // truncated sequence
  EXPECT_FALSE(CheckText(std::string("a\0b", 3), &why));
  EXPECT_EQ(why, "expected text, found a NUL byte at offset 1 (binary data?)");
  EXPECT_FALSE(CheckText("a\rb", &why));
  EXPECT_EQ(why, "expected text without control characters, found byte 0x0D at offset 1");
  EXPECT_EQ(Quote("a\tb"), "'a\\x09b'");
  EXPECT_EQ(Quote(std::string(70, 'x')), "'" + std::string(60, 'x') + "...'");
}

TEST(NumberFormatTest, ShortestRoundTrip) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(6378137.0), "6378137");
  EXPECT_EQ(FormatNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatNumber(-0.0), "-0");
  EXPECT_EQ(FormatNumber(6.5e-6), "6.5e-06");
}

}  // namespace
}  // namespace boresight::io
