// Gauge and sign: a known theta put into the simulator comes back from every solver with
// the same sign and axis order (one axis at a time, so a swapped or negated axis shows).
#include <gtest/gtest.h>

#include "ba/calib/calibrate.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

TEST(GaugeSignTest, OneAxisAtATimeComesBackOnThatAxisWithItsSign) {
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {+1.0, -1.0}) {
      ScenarioOptions o = testing::NoiseFree(testing::Table2());
      Eigen::Vector3d theta = Eigen::Vector3d::Zero();
      theta[axis] = sign * 300.0 * kArcsecToRad;  // 5 arcmin
      o.theta_true_rad = theta;
      const auto c = testing::Simulated(o, 9, 0);
      CalibrateOptions options;
      ASSERT_TRUE(ParseSolvers("all", &options.solvers));
      options.iterated.iterations = 5;
      options.fuzzy.passes = 600;
      CalibrationRun run;
      std::string error;
      ASSERT_TRUE(RunCalibration(c->data, options, &run, &error)) << error;
      for (const CalibrationResult& r : run.results) {
        const Eigen::Vector3d est = r.cameras[0].theta_rad * kRadToArcsec;
        // Noise-free: the exact solvers recover 300" to 1e-4"; linear keeps a second-
        // order error and the fuzzy observer a small remainder, both far below 150".
        const double tol = (r.solver == "ceres" || r.solver == "iterated") ? 1e-4 : 150.0;
        for (int i = 0; i < 3; ++i)
          EXPECT_NEAR(est[i], theta[i] * kRadToArcsec, tol)
              << r.solver << " axis " << axis + 1 << " sign " << sign << " component " << i + 1;
        EXPECT_GT(sign * est[axis], 150.0) << r.solver;
      }
    }
  }
}

}  // namespace
}  // namespace boresight
