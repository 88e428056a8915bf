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
        // Noise-free: the exact solvers recover 300" to 1e-4" (measured worst 4e-8").
        // linear: one step from theta = 0 leaves the second-order term of the rotation,
        // O(theta^2) (theta^2 / 2 = 0.22" at 300"); measured worst 0.0106" (component 3
        // for a theta on axis 1 or 2, the same for both signs, as an even error is);
        // 0.03" is ~3x that. fuzzy: the observer's remaining lag, which falls as 1/N_L
        // (measured on axis 3: 0.0131" at 300 passes, 0.0065" at 600, 0.0033" at 1200;
        // at most 1e-5" elsewhere); 0.02" is ~3x the 600-pass figure. Both are 1e-4 of
        // the signal, so a sign, a swapped axis or a 1e-3 scale error (0.3") fails.
        double tol = 1e-4;
        if (r.solver == "linear") tol = 0.03;
        if (r.solver == "fuzzy") tol = 0.02;
        for (int i = 0; i < 3; ++i)
          EXPECT_NEAR(est[i], theta[i] * kRadToArcsec, tol)
              << r.solver << " axis " << axis + 1 << " sign " << sign << " component "
              << i + 1;
        EXPECT_GT(sign * est[axis], 150.0) << r.solver;
      }
    }
  }
}

}  // namespace
}  // namespace boresight
