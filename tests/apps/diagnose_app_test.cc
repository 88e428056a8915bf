// `boresight validate --diagnose` through the real executable: the bundled campaign
// set (data/examples/campaign) with its quaternions rewritten in each wrong convention
// (scalar last, inverse, both), its time tags in GPS time, and every sigma
// divided by 3600; a simulated telemetry pass with its streams 18 s late (GPS time).
// Each time --diagnose must name the reading that undoes the corruption as its best.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "app_test_util.h"
#include "ba/geometry/utc_time.h"
#include "io/number_format.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

// Rewrites every data row of the CSV file `path` with `edit` (header -> column index).
void EditCsv(const std::string& path,
             const std::function<void(const std::vector<std::string>& header,
                                      std::vector<std::string>* row)>& edit) {
  std::istringstream in(ReadFile(path));
  std::string line, out;
  std::getline(in, line);
  const std::vector<std::string> header = Split(line);
  out = line + "\n";
  while (std::getline(in, line)) {
    std::vector<std::string> row = Split(line);
    row.resize(header.size());  // getline drops a trailing empty field
    edit(header, &row);
    for (size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + row[i];
    out += "\n";
  }
  std::ofstream(path, std::ios::trunc) << out;
}

int Column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// The corruptions: how a writer in another convention would fill qw..qz.
enum class Corruption { kScalarLast, kInverse, kScalarLastInverse };

void CorruptQuaternions(const std::string& path, Corruption c) {
  EditCsv(path, [c](const std::vector<std::string>& h, std::vector<std::string>* row) {
    const int w = Column(h, "qw_ie"), x = Column(h, "qx_ie"), y = Column(h, "qy_ie"),
              z = Column(h, "qz_ie");
    std::vector<std::string> q = {(*row)[w], (*row)[x], (*row)[y], (*row)[z]};
    auto negate = [](const std::string& s) {
      return s[0] == '-' ? s.substr(1) : "-" + s;
    };
    if (c != Corruption::kScalarLast)  // the inverse: the vector part negated
      for (int i = 1; i < 4; ++i) q[i] = negate(q[i]);
    if (c != Corruption::kInverse) q = {q[1], q[2], q[3], q[0]};  // x, y, z, w
    (*row)[w] = q[0];
    (*row)[x] = q[1];
    (*row)[y] = q[2];
    (*row)[z] = q[3];
  });
}

// GPS time of each t_utc: UTC + (TAI - UTC) - 19 s, by ERFA.
void ToGpsTime(const std::string& path) {
  EditCsv(path, [](const std::vector<std::string>& h, std::vector<std::string>* row) {
    std::string& t = (*row)[Column(h, "t_utc")];
    UtcTime utc;
    std::string error;
    ASSERT_TRUE(ParseIsoUtc(t, &utc, &error)) << error;
    t = FormatIsoUtc(AddSeconds(utc, TaiMinusUtcS(ModifiedJulianDate(utc)) - 19.0), 6);
  });
}

void DivideSigmas(const std::string& path, double factor) {
  EditCsv(path,
          [factor](const std::vector<std::string>& h, std::vector<std::string>* row) {
            for (size_t i = 0; i < h.size(); ++i)
              if (h[i].rfind("sigma_", 0) == 0 && !(*row)[i].empty())
                (*row)[i] = io::FormatNumber(std::stod((*row)[i]) / factor);
          });
}

class DiagnoseAppTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = MakeTempDir("diagnose");
    ASSERT_FALSE(dir_.empty());
    set_ = dir_ + "/set";
    fs::copy(kSource + "/data/examples/campaign", set_, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The line of the best reading ("  * NAME: RMS ...") and the verdict lines.
  std::string Diagnose(const std::string& set) {
    const CommandResult r = RunBoresight("validate --dataset=" + set + " --diagnose");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    out_ = r.out;
    std::istringstream in(r.out);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("  * ", 0) == 0) return line.substr(4, line.find(':') - 4);
    ADD_FAILURE() << "no best line in\n" << r.out << r.err;
    return "";
  }
  bool Says(const std::string& text) const {
    return out_.find(text) != std::string::npos;
  }
  // "RMS r px, median m px" of the reading `name` in the last output.
  std::string Figure(const std::string& name) const {
    std::istringstream in(out_);
    for (std::string line; std::getline(in, line);)
      if (line.size() > 4 && line.compare(4, name.size() + 2, name + ": ") == 0)
        return line.substr(4 + name.size() + 2);
    ADD_FAILURE() << "no reading " << name << " in\n" << out_;
    return "";
  }

  std::string dir_, set_, out_;
};

TEST_F(DiagnoseAppTest, TheBundledSetReadsAsWritten) {
  EXPECT_EQ(Diagnose(set_), "as written (w, x, y, z), times UTC");
  // At theta = 0 the markers miss by the true boresight's cross-axis part (truth/:
  // t1 = -119.450", t2 = -300.451"): 323.3" at focal 1.5633 m and 7 um pixels is 350 px.
  // 2 %: the star-tracker, GPS and catalogue errors of the set and t3's roll of the
  // off-centre markers (465 px out, 106": 0.24 px) move it a little.
  const double expected_px = std::hypot(119.44997282353462, 300.45080760166195) /
                             206264.806 * 1.563333333 / 7e-6;
  const std::string figure = Figure("as written (w, x, y, z), times UTC");
  EXPECT_NEAR(std::stod(figure.substr(4)), expected_px, 0.02 * expected_px) << figure;
  EXPECT_TRUE(Says("  quaternions: read as written (docs/format.md)\n")) << out_;
  EXPECT_TRUE(Says("consistent with the stated sigmas")) << out_;
}

TEST_F(DiagnoseAppTest, NamesTheQuaternionConventionOfACorruptedSet) {
  const std::string images = set_ + "/images.csv";
  const std::string original = ReadFile(images);
  const std::vector<std::pair<Corruption, std::string>> cases = {
      {Corruption::kScalarLast, "scalar last (x, y, z, w), times UTC"},
      {Corruption::kInverse, "inverse (w, x, y, z of the conjugate), times UTC"},
      {Corruption::kScalarLastInverse,
       "scalar last and inverse (x, y, z, w of the conjugate), times UTC"}};
  for (const auto& [corruption, reading] : cases) {
    std::ofstream(images, std::ios::trunc) << original;
    CorruptQuaternions(images, corruption);
    EXPECT_EQ(Diagnose(set_), reading);
    EXPECT_TRUE(Says("  quaternions: not as written")) << out_;
  }
}

// Every tag 18 s late only turns the Earth by 4.5 arcmin under the inertial attitude,
// which the campaign's boresight error (5 arcmin) can mimic or cancel: the GPS reading
// gives back the clean set's figure exactly, and the verdict says the scales are not
// told apart rather than naming one.
TEST_F(DiagnoseAppTest, GpsTimeTagsOfAPoseSetAreNotToldApart) {
  Diagnose(set_);
  const std::string clean = Figure("as written (w, x, y, z), times UTC");
  ToGpsTime(set_ + "/images.csv");
  Diagnose(set_);
  EXPECT_EQ(Figure("as written (w, x, y, z), times GPS (UTC + TAI-UTC - 19 s)"), clean);
  EXPECT_NE(Figure("as written (w, x, y, z), times UTC"), clean);
  EXPECT_TRUE(Says("  time tags: not told apart")) << out_;
}

// Streams in GPS time against images in UTC: 18 s of orbit between them.
TEST_F(DiagnoseAppTest, NamesTelemetryStreamsInGpsTime) {
  const std::string tel = dir_ + "/tel";
  const CommandResult sim =
      RunBoresight("simulate --flagfile=" + kSource +
                   "/data/experiments/telemetry.flags --seed=1 --out=" + tel);
  ASSERT_EQ(sim.exit_code, 0) << sim.err << sim.out;
  ToGpsTime(tel + "/attitude.csv");
  ToGpsTime(tel + "/ephemeris.csv");
  EXPECT_EQ(Diagnose(tel),
            "as written (w, x, y, z), attitude.csv and "
            "ephemeris.csv in GPS time, images.csv in UTC");
  EXPECT_TRUE(Says("  time tags: not UTC")) << out_;
}

// Every sigma 3600 times too small (arcsec written as degrees): sigma0 x 3600.
TEST_F(DiagnoseAppTest, NamesTheUnitFactorOfSigmasTooSmall) {
  for (const char* file : {"images.csv", "observations.csv", "points.csv"})
    DivideSigmas(set_ + "/" + file, 3600.0);
  EXPECT_EQ(Diagnose(set_), "as written (w, x, y, z), times UTC");
  EXPECT_TRUE(Says("times too small, near the factor 3600 of arcsec given in degrees"))
      << out_;
}

}  // namespace
}  // namespace boresight::testing
