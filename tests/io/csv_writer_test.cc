// CsvWriter's messages: a number that is not finite is refused with the file, row and
// column, and a file of an output directory's temporary (DIR.tmp-<pid>/) is named as it
// would be committed, never by the temporary that a failed run removes.
#include "io/csv_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace boresight::io {
namespace {

TEST(CsvWriterTest, NonFiniteNumberNamesTheCommittedFile) {
  CsvWriter out("out/run.tmp-12345/points.csv", {"point_id", "x_m"});
  out.Id("P1");
  out.Number(std::numeric_limits<double>::quiet_NaN());
  out.EndRow();
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error(),
            "out/run/points.csv: row 1: column x_m: expected a finite number, found nan");
}

TEST(CsvWriterTest, LabelsWithoutATemporaryAreKept) {
  // ".tmp-" not followed by digits and a folder is part of a name, not a temporary.
  for (const char* label : {"a.tmp-x/f.csv", "dir.tmp-12", "f.csv", "a.tmp-/f.csv"}) {
    CsvWriter out(label, {"x_m"});
    out.Number(INFINITY);
    out.EndRow();
    EXPECT_EQ(
        out.error(),
        std::string(label) + ": row 1: column x_m: expected a finite number, found inf");
  }
}

}  // namespace
}  // namespace boresight::io
