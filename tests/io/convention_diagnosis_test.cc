// ReadAs and DiagnoseConventions on the bundled campaign set, in memory: each reading
// undoes the corruption it names exactly (the quaternion bit for bit, the time tags by
// ERFA's 18 s of 2026), and a set corrupted in memory is diagnosed as the CLI test finds.
#include "ba/model/convention_diagnosis.h"

#include <gtest/gtest.h>

#include <string>

#include "ba/geometry/utc_time.h"
#include "io/image_set_io.h"

namespace boresight {
namespace {

ImageSet Campaign() {
  ImageSet set;
  std::string error;
  EXPECT_TRUE(io::ReadImageSet(
      std::string(BORESIGHT_SOURCE_DIR) + "/data/examples/campaign", &set, &error))
      << error;
  return set;
}

TEST(ConventionDiagnosisTest, EachReadingUndoesItsCorruption) {
  const ImageSet clean = Campaign();
  ASSERT_FALSE(clean.images.empty());
  const Eigen::Quaterniond q = clean.images[0].q_attitude;
  ImageSet corrupted = clean;
  // A scalar-last writer: columns qw..qz hold x, y, z, w.
  corrupted.images[0].q_attitude = Eigen::Quaterniond(q.x(), q.y(), q.z(), q.w());
  const Eigen::Quaterniond back =
      ReadAs(corrupted, QuaternionReading::kScalarLast, TimeScaleReading::kUtc)
          .images[0]
          .q_attitude;
  EXPECT_EQ(back.coeffs(), q.coeffs());
  corrupted.images[0].q_attitude = q.conjugate();
  EXPECT_EQ(ReadAs(corrupted, QuaternionReading::kInverse, TimeScaleReading::kUtc)
                .images[0]
                .q_attitude.coeffs(),
            q.coeffs());
  // GPS time is UTC + 18 s in 2026 (TAI - UTC 37 s, GPS = TAI - 19 s).
  const ImageSet gps =
      ReadAs(clean, QuaternionReading::kAsWritten, TimeScaleReading::kGps);
  EXPECT_NEAR(SecondsBetween(gps.images[0].time, clean.images[0].time), 18.0, 1e-6);
  const ImageSet tai =
      ReadAs(clean, QuaternionReading::kAsWritten, TimeScaleReading::kTai);
  EXPECT_NEAR(SecondsBetween(tai.images[0].time, clean.images[0].time), 37.0, 1e-6);
  // Without streams the stream-only readings are not offered.
  const ConventionDiagnosis d = DiagnoseConventions(clean);
  EXPECT_EQ(d.hypotheses.size(), 12u);  // 4 quaternion readings x UTC, GPS, TAI
  EXPECT_TRUE(d.time_enters);
  EXPECT_EQ(d.best, 0);
}

TEST(ConventionDiagnosisTest, AnInverseSetIsDiagnosedAsInverse) {
  ImageSet set = Campaign();
  for (Image& image : set.images) image.q_attitude = image.q_attitude.conjugate();
  const ConventionDiagnosis d = DiagnoseConventions(set);
  const ConventionHypothesis& best = d.hypotheses[d.best];
  EXPECT_EQ(best.quaternion, QuaternionReading::kInverse);
  EXPECT_EQ(best.time, TimeScaleReading::kUtc);
  // The clean set's figure, to rounding: the reading gives back the same rotations.
  const ConventionDiagnosis clean = DiagnoseConventions(Campaign());
  EXPECT_NEAR(best.rms_px, clean.hypotheses[clean.best].rms_px, 1e-6);
  EXPECT_EQ(best.n_not_projected, 0);
}

}  // namespace
}  // namespace boresight
