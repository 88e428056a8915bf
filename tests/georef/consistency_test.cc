// Covariance honesty of two-image geo-referencing: over 200 seeded runs of Table 3 (true
// calibration; star tracker, GPS and pixel rounding errors on) the reported east/north/
// up sd of each object must match the scatter of its errors within 15 %.
#include <gtest/gtest.h>

#include <iostream>

#include "ba/geometry/wgs84.h"
#include "tests/georef/georef_test_util.h"

namespace boresight::testing {
namespace {

TEST(ConsistencyTest, ReportedSdMatchesMonteCarloScatterTwoImages) {
  constexpr int kRuns = 200;
  constexpr int kObjects = 16;
  std::vector<Eigen::Vector3d> sum_sq(kObjects, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> sum_var(kObjects, Eigen::Vector3d::Zero());
  for (int run = 0; run < kRuns; ++run) {
    const auto c = SimulateGeoref(Table3(), 31, run);
    GeorefResult r;
    std::string error;
    ASSERT_TRUE(RunGeoref(c->context, GeorefOptions{}, &r, &error)) << error;
    ASSERT_EQ(static_cast<int>(r.points.size()), kObjects);
    for (int i = 0; i < kObjects; ++i) {
      const LocatedPoint& p = r.points[i];
      ASSERT_TRUE(p.accuracy.has_value());
      const Eigen::Vector3d truth = c->report.truth.point_position_j[p.point];
      const Geodetic g = GeodeticFromEcef(truth);
      const Eigen::Vector3d err =
          EcefFromEnu(g.lat_rad, g.lon_rad).transpose() * (p.position_m - truth);
      sum_sq[i] += err.cwiseProduct(err);
      sum_var[i] += p.accuracy->sd_enu_m.cwiseProduct(p.accuracy->sd_enu_m);
    }
  }
  // With 200 runs the sd of an empirical sd is 1/sqrt(400) = 5 %: 15 % is 3 sigma.
  double worst = 0.0;
  for (int i = 0; i < kObjects; ++i) {
    const Eigen::Vector3d scatter = (sum_sq[i] / kRuns).cwiseSqrt();
    const Eigen::Vector3d reported = (sum_var[i] / kRuns).cwiseSqrt();
    for (int a = 0; a < 3; ++a) {
      const double ratio = reported[a] / scatter[a];
      worst = std::max(worst, std::fabs(ratio - 1.0));
      EXPECT_NEAR(ratio, 1.0, 0.15) << "object " << i + 1 << " axis " << a << " reported "
                                    << reported[a] << " scatter " << scatter[a];
    }
    if (i == 6)
      std::cout << "O7 scatter E/N/U " << scatter.transpose() << " m, reported "
                << reported.transpose() << " m\n";
  }
  std::cout << "largest |reported/scatter - 1| over 16 objects x 3 axes: " << worst
            << "\n";
}

}  // namespace
}  // namespace boresight::testing
