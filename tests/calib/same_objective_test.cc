// Two solvers, one objective: Ceres minimising the paper's direction residual with every
// nuisance block held (the objective of equation (1) weighted by 1/DirectionSigma^2)
// must land where iterated least squares of equation (1) lands, on noisy data.
#include <gtest/gtest.h>

#include "ba/calib/ceres_calibration.h"
#include "ba/calib/reference_solvers.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

TEST(SameObjectiveTest, CeresDirectionModelEqualsIteratedLeastSquares) {
  for (int run = 0; run < 5; ++run) {
    const auto c = testing::Simulated(testing::Table1(), 3, run);
    std::string error;
    CeresCalibrationOptions options;
    options.model = MeasurementModel::kDirection;
    options.estimate_points = options.estimate_attitudes = options.estimate_positions =
        options.estimate_focal = false;
    options.solver.function_tolerance = 0.0;
    options.solver.gradient_tolerance = 0.0;
    options.solver.parameter_tolerance = 1e-15;
    CalibrationResult ceres_result, iterated;
    ASSERT_TRUE(SolveCeres(c->data, options, &ceres_result, &error)) << error;
    IteratedOptions it;
    it.iterations = 20;  // Gauss-Newton converges in ~3; 20 leaves it at its fixed point
    ASSERT_TRUE(SolveIterated(c->data, it, &iterated, &error)) << error;
    const Eigen::Vector3d diff =
        (ceres_result.cameras[0].theta_rad - iterated.cameras[0].theta_rad) * kRadToArcsec;
    // The floor of this comparison is double precision, not the solvers: z = e_J* - e_J
    // is a difference of unit vectors (rounding 1e-16) whitened by ~4e-6 rad, so the
    // cost carries ~1e-11 of rounding noise; Levenberg-Marquardt accepts steps by cost
    // decrease, so along t3 (the flattest direction) it stops where the decrease drowns
    // in that noise, while Gauss-Newton's fixed point is set by the gradient. Measured: < 1e-8" on 3 of these runs, 0.9e-6" and 1.6e-6" on the others;
    // the 1e-6" is at this floor, so the bound is 1e-5" (5e-11 rad).
    EXPECT_LT(diff.head<2>().cwiseAbs().maxCoeff(), 1e-6) << diff.transpose();
    EXPECT_LT(std::abs(diff[2]), 1e-5) << diff.transpose();
    EXPECT_NEAR(ceres_result.final_cost, iterated.final_cost,
                1e-9 * std::max(1.0, iterated.final_cost));
  }
}

}  // namespace
}  // namespace boresight
